# readings.runs.Pe_main is one of readings.runs.Pe
# expect: config key readings.runs.Pe_main: got 17.0
# expect: allowed: one of readings.runs.Pe [13.0, 60.0]
readings:
  runs: {Pe_main: 17.0}
