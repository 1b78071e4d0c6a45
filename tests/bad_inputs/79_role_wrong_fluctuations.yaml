# issue 27, item 4: fig9's rigid role given the run with length fluctuations: refused
# expect: config key targets.fig9.roles.rigid: got 'square_pe13_dl', a run with length fluctuations
# expect: allowed: a run without them
targets:
  fig9: {roles: {rigid: square_pe13_dl}}
