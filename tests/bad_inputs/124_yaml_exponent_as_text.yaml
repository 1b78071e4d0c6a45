# YAML 1.1 reads 1e3 (no decimal point) as text: refused with a hint
# expect: config key analysis.min_exit_s: got '1e3'
# expect: allowed: a value of type number (YAML 1.1 reads 1e3 as text: write 1.0e+3, with a decimal point and a signed exponent)
analysis: {min_exit_s: 1e3}
