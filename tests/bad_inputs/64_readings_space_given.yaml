# issue 23: the readings search's space is derived from choices:, not given under readings:
# expect: config key readings.simulation: got
# expect: set choices.<name>.search instead
readings:
  simulation: {dt_s: [0.01]}
