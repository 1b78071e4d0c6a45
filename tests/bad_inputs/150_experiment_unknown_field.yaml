# an unknown key of an experiment
# expect: config key experiments.square_pe13.colour: unknown key
# expect: allowed keys here: ['Pe', 'chamber', 'lanes', 'length_fluctu
experiments:
  square_pe13: {colour: red}
