# semantic: sampling a whole number of frames
# expect: config key analysis.sample_interval_s
# expect: got 0.15
# expect: allowed: a whole multiple
analysis:
  sample_interval_s: 0.15
