# readings.screening.repeats above 8
# expect: config key readings.screening.repeats: got 9
# expect: allowed: a number <= 8
readings:
  screening: {repeats: 9}
