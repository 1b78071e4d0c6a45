# issue 27, item 1: a run name starting with '.' would be a hidden file under results/
# expect: config key experiments..hidden: got '.hidden'
# expect: allowed: a name of 1-100 characters from [A-Za-z0-9_.-], not starting
experiments:
  .hidden: {chamber: square40, Pe: 13.0, length_fluctuations: false, n_shards: 1, lanes: 1, shard_duration_s: 1000.0, record_interval_s: 1.0}
