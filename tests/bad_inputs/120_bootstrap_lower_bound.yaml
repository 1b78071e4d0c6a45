# too few bootstrap resamples for a 95 % interval
# expect: config key analysis.bootstrap_resamples: got 99
# expect: allowed: a number >= 100
analysis: {bootstrap_resamples: 99}
