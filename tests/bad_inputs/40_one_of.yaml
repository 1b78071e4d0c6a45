# schema oneOf
# expect: config key targets.fig5.shard_duration_s
# expect: got 'long'
# expect: allowed: a positive number or a list of positive numbers, or 'by_pe'
targets:
  fig5: {shard_duration_s: long}
