# a sampling interval in the search grid below zero
# expect: config key choices.sample_s.search: got -1.0
# expect: allowed: a number > 0
choices:
  sample_s: {search: [frames, -1.0]}
