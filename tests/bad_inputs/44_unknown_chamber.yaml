# semantic: an experiment's chamber must exist
# expect: config key experiments.square_pe13.chamber
# expect: got 'hexagon40'
# expect: allowed: one of the chambers
experiments:
  square_pe13: {chamber: hexagon40}
