# issue 12 item 6: a duration that is not a whole number of frames
# expect: run 'square_pe13' (from experiments.square_pe13)
# expect: shard_duration_s = 1500.07 s
# expect: allowed: a whole multiple of its record_interval_s = 0.1 s
experiments:
  square_pe13: {shard_duration_s: 1500.07}
