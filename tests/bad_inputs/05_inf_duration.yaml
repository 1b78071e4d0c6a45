# issue 12 item 1: infinite shard duration
# expect: config key experiments.square_pe13.shard_duration_s
# expect: got inf
# expect: allowed: a finite number
experiments:
  square_pe13: {shard_duration_s: .inf}
