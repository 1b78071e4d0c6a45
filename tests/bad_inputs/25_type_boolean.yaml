# schema type: a string for a boolean
# expect: config key experiments.square_pe13.length_fluctuations
# expect: got 'yes'
# expect: allowed: a value of type boolean
experiments:
  square_pe13: {length_fluctuations: 'yes'}
