# semantic: fig2d frames divide the sampling interval
# expect: config key targets.fig2d.record_interval_s
# expect: got 0.3
# expect: allowed: a divisor of analysis.sample_interval_s=1.0
targets:
  fig2d: {record_interval_s: 0.3}
