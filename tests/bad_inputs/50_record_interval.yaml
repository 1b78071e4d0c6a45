# semantic: frames a whole number of steps
# expect: config key experiments.square_pe13.record_interval_s
# expect: got 0.0125
# expect: allowed: a whole multiple of model.dt_s
experiments:
  square_pe13: {record_interval_s: 0.0125}
