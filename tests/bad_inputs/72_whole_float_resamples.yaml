# issue 27, item 6: bootstrap_resamples: 200.0 failed in a job
# expect: config key analysis.bootstrap_resamples: got 200.0
# expect: allowed: a value of type integer
analysis:
  bootstrap_resamples: 200.0
