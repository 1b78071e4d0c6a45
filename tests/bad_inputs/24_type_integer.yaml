# schema type: a fraction for an integer
# expect: config key targets.fig5.lanes
# expect: got 2.5
# expect: allowed: a value of type integer
targets:
  fig5: {lanes: 2.5}
