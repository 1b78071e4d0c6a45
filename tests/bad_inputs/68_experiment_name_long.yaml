# issue 27, item 1: a 300-character name (ENAMETOOLONG inside a job before) is refused
# expect: config key experiments.xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx
# expect: allowed: a name of 1-100 characters
experiments:
  xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx: {chamber: square40, Pe: 13.0, length_fluctuations: false, n_shards: 1, lanes: 1, shard_duration_s: 1000.0,
       record_interval_s: 1.0}
