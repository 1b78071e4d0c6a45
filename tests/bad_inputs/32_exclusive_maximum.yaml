# schema exclusiveMaximum
# expect: config key targets.fig4d.psi0_over_psio.0
# expect: got 1.0
# expect: allowed: a number < 1
targets:
  fig4d: {psi0_over_psio: [1.0]}
