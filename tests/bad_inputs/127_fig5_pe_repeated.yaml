# a repeated Pe in a sweep is one run analysed twice
# expect: config key targets.fig5.Pe: got [13.0, 13.0]
# expect: allowed: a list without repeated values (each value is one run or one
targets:
  fig5: {Pe: [13.0, 13.0]}
