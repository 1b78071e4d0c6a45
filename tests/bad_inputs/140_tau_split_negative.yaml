# a negative split of the stay times
# expect: config key analysis.tau_split_s: got -1
# expect: allowed: a number > 0
analysis: {tau_split_s: -1}
