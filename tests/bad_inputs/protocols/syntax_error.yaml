model:
  dt_s: 0.01
  sliding: [project
analysis:
  d_c_mm: 2.0
