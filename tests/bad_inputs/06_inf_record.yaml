# issue 12 item 1: infinite record interval
# expect: config key experiments.square_pe13.record_interval_s
# expect: got inf
# expect: allowed: a finite number
experiments:
  square_pe13: {record_interval_s: .inf}
