# a repeated ratio is one run analysed twice
# expect: config key targets.fig2d.lr_over_l: got [1.0, 1.0]
# expect: allowed: a list without repeated values (each value is one run or one
targets:
  fig2d: {lr_over_l: [1.0, 1.0]}
