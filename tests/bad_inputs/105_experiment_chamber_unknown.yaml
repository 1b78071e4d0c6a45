# an experiment's chamber is one declared under chambers:
# expect: config key experiments.square_pe13.chamber: got 'nowhere'
# expect: allowed: one of the chambers ['circle20', 'lshape40', 'square40']
experiments:
  square_pe13: {chamber: nowhere}
