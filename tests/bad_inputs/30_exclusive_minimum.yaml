# schema exclusiveMinimum
# expect: config key analysis.d_c_mm
# expect: got 0
# expect: allowed: a number > 0
analysis:
  d_c_mm: 0
