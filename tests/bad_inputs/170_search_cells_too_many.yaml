# issue 39, item 11: each grid within its 32 values, but the simulation grids multiply: 24 x 3 x 2 x 2 x 2 x 4 x 2 = 4608 cells (tests/tiny.yaml searches one sliding realisation: this file all three) to plan
# expect: config key choices (the readings search's grids): got 4608 simulation cells in their full factorial
# expect: allowed: at most 4096 (MAX_FACTORIAL
choices:
  sliding: {search: [slide_excess, slide_all, project]}
  dt_s: {search: [0.002, 0.004, 0.006, 0.008, 0.01, 0.012, 0.014, 0.016, 0.018, 0.02, 0.022, 0.024, 0.026, 0.028, 0.03, 0.032, 0.034, 0.036, 0.038, 0.04, 0.042, 0.044, 0.046, 0.048]}
  length_bounds_mm: {search: [{l_min_mm: 7.5, l_max_mm: 22.5}, {l_min_mm: 10.0, l_max_mm: 20.0}, {l_min_mm: 8.0, l_max_mm: 22.0}, {l_min_mm: 9.0, l_max_mm: 21.0}]}
