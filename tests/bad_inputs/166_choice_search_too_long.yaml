# issue 39, item 11: a 400-value dt grid took 122 s and 568 MB to plan, for every target
# expect: config key choices.dt_s.search: got 40 values
# expect: allowed: at most 32
choices:
  dt_s: {search: [0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05, 0.055, 0.06, 0.065, 0.07, 0.075, 0.08, 0.085, 0.09, 0.095, 0.1, 0.105, 0.11, 0.115, 0.12, 0.125, 0.13, 0.135, 0.14, 0.145, 0.15, 0.155, 0.16, 0.165, 0.17, 0.175, 0.18, 0.185, 0.19, 0.195, 0.2]}
