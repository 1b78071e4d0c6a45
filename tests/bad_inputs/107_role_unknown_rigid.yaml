# a role names a declared experiment
# expect: config key targets.fig8.roles.rigid: got 'nowhere'
# expect: allowed: one of the experiments ['circle_pe9.5', 'square_pe13', 'squa
targets:
  fig8: {roles: {rigid: nowhere, fluct: square_pe13_dl}}
