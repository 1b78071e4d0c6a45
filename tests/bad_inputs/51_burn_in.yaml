# semantic: a burn-in shorter than every run
# expect: config key experiments.square_pe13.shard_duration_s
# expect: got 1500.0
# expect: allowed: longer than analysis.burn_in_s=5000.0
analysis:
  burn_in_s: 5000.0
