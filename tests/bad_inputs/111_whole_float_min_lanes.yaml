# issue 27, item 6: a whole-number float where a count is asked for
# expect: config key readings.refine.min_lanes: got 8.0
# expect: allowed: a value of type integer
readings:
  refine: {min_lanes: 8.0}
