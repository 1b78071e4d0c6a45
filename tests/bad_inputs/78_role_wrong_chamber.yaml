# issue 27, item 4: fig6b given the square run drew it inside a "circle" of R = 40 mm: refused
# expect: config key targets.fig6b.roles.run: got 'square_pe13', a run in a square chamber
# expect: allowed: a run in a circle chamber
targets:
  fig6b: {roles: {run: square_pe13}}
