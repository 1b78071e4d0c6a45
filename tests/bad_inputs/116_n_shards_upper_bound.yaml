# issue 27, item 11: planning 20000 shards took 141 s; a run has at most 1000 shards (one job each)
# expect: config key experiments.square_pe13.n_shards: got 100000
# expect: allowed: a number <= 1000
experiments:
  square_pe13: {n_shards: 100000}
