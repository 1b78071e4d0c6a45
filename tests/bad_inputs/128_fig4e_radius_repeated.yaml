# a repeated radius is one run analysed twice
# expect: config key targets.fig4e.R_mm: got [15.0, 15.0]
# expect: allowed: a list without repeated values (each value is one run or one
targets:
  fig4e: {R_mm: [15.0, 15.0]}
