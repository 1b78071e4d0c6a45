# issue 27, item 5: a bin of 1e-9 rad / 1e-9 s asked for 14 and 261 GiB inside a job: refused
# expect: config key analysis.psi_bin_rad: got 1e-09, allowed: at least 4.71e-05
# expect: config key analysis.tau_bin_s: got 1e-09, allowed: at least 0.00015
analysis:
  psi_bin_rad: 1.0e-9
  tau_bin_s: 1.0e-9
