# schema minimum: too few bootstrap resamples
# expect: config key analysis.bootstrap_resamples
# expect: got 10
# expect: allowed: a number >= 100
analysis:
  bootstrap_resamples: 10
