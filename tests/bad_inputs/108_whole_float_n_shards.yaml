# issue 27, item 6: a whole-number float where a count is asked for
# expect: config key experiments.square_pe13.n_shards: got 2.0
# expect: allowed: a value of type integer
experiments:
  square_pe13: {n_shards: 2.0}
