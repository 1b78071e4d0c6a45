# issue 27, item 6: a whole-number float where a count is asked for
# expect: config key targets.fig5.lanes: got 2.0
# expect: allowed: a value of type integer
targets:
  fig5: {lanes: 2.0}
