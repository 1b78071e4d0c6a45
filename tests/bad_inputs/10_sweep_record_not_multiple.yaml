# issue 12 item 2: a target's runs are validated
# expect: run 'sweep_pe4' (from targets.fig5)
# expect: record_interval_s = 0.0125 s
# expect: allowed: a whole multiple of its dt = 0.005 s
targets:
  fig5: {record_interval_s: 0.0125}
