# issue 27, item 1: a run's name becomes a file name: one with '/' or '..' is refused by the validator
# expect: config key experiments.../../../../tmp/relpwn_rigid: got '../../../../tmp/relpwn_rigid'
# expect: allowed: a name of 1-100 characters from [A-Za-z0-9_.-]
experiments:
  ../../../../tmp/relpwn_rigid: {chamber: square40, Pe: 13.0, length_fluctuations: false, n_shards: 1, lanes: 1,
                                 shard_duration_s: 1000.0, record_interval_s: 1.0}
targets:
  fig8: {roles: {rigid: ../../../../tmp/relpwn_rigid}}
