# issue 12 item 1: NaN Peclet number
# expect: config key experiments.square_pe13.Pe
# expect: got nan
# expect: allowed: a finite number
experiments:
  square_pe13: {Pe: .nan}
