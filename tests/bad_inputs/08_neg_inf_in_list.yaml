# issue 12 item 1: -inf inside a list
# expect: config key targets.fig5.Pe.1
# expect: got -inf
# expect: allowed: a finite number
targets:
  fig5: {Pe: [4.0, -.inf]}
