# issue 39, item 5: d_c 50 mm in the 40 mm square was built (the corner region covered the chamber)
# expect: config key analysis.d_c_mm: got 50.0
# expect: allowed: below 10 mm, half the shortest wall (20 mm, chambers.lshape40)
analysis:
  d_c_mm: 50.0
