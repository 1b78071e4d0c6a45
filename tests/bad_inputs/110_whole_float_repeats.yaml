# issue 27, item 6: a whole-number float where a count is asked for
# expect: config key readings.screening.repeats: got 2.0
# expect: allowed: a value of type integer
readings:
  screening: {repeats: 2.0}
