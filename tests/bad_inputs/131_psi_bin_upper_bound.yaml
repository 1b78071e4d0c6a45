# a psi bin above 1 rad
# expect: config key analysis.psi_bin_rad: got 1.5
# expect: allowed: a number <= 1.0
analysis: {psi_bin_rad: 1.5}
