# issue 27, item 6: a whole-number float where a count is asked for
# expect: config key targets.corner_angle.lanes: got 2.0
# expect: allowed: a value of type integer
targets:
  corner_angle: {lanes: 2.0}
