# issue 27, item 1: a YAML key that is no string (40, no) is refused, not a traceback
# expect: config key experiments.40: got 40
# expect: a string
experiments:
  40: {chamber: square40, Pe: 13.0, length_fluctuations: false, n_shards: 1, lanes: 1, shard_duration_s: 1000.0,
       record_interval_s: 1.0}
