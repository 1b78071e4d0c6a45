# issue 27, item 8: fig7's record interval is a config key now (it was 0.1 s in code), checked like any run's
# expect: run 'traj_pe13' (from targets.fig7): record_interval_s = 0.0123 s
# expect: allowed: a whole multiple of its dt = 0.005 s
targets:
  fig7: {record_interval_s: 0.0123}
