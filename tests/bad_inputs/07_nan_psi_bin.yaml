# issue 12 item 1: NaN bin width of P(psi_c)
# expect: config key analysis.psi_bin_rad
# expect: got nan
# expect: allowed: a finite number
analysis:
  psi_bin_rad: .nan
