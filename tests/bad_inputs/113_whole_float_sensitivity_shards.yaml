# issue 27, item 6: a whole-number float where a count is asked for
# expect: config key sensitivity.n_shards: got 2.0
# expect: allowed: a value of type integer
sensitivity: {n_shards: 2.0}
