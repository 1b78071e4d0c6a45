# semantic: one duration or one per Pe
# expect: config key targets.fig5.shard_duration_s
# expect: got 2 values
# expect: allowed: one number, one per targets.fig5.Pe (3), or 'by_pe'
targets:
  fig5: {shard_duration_s: [1000.0, 2000.0]}
