# issue 27, item 6: a whole-number float where a count is asked for
# expect: config key targets.polygon.n_shards: got 1.0
# expect: allowed: a value of type integer
targets:
  polygon: {n_shards: 1.0}
