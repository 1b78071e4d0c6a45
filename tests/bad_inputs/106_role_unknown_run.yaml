# a role names a declared experiment
# expect: config key targets.fig3b.roles.run: got 'nowhere'
# expect: allowed: one of the experiments ['circle_pe9.5', 'square_pe13', 'squa
targets:
  fig3b: {roles: {run: nowhere}}
