# an unknown stay-end rule
# expect: config key analysis.stay_end_rule: got 'never'
# expect: allowed: one of 'any_exit', 'min_exit'
analysis: {stay_end_rule: never}
