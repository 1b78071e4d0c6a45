# psi_0 / psi_o must lie in (0, 1)
# expect: config key targets.fig4d.psi0_over_psio.0: got 1.0
# expect: allowed: a number < 1
targets:
  fig4d: {psi0_over_psio: [1.0]}
