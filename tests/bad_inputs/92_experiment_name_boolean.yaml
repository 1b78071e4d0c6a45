# issue 27, item 1: a YAML key read as a boolean (no) is no name
# expect: config key experiments.False: got False
# expect: allowed: a name of 1-100 characters from [A-Za-z0-9_.-], not starting
experiments:
  no: {chamber: square40, Pe: 13.0, length_fluctuations: false, n_shards: 1, lanes: 1, shard_duration_s: 1000.0, record_interval_s: 1.0}
