# issue 39, item 11: each grid within its 32 values, but the grids multiply: with tests/tiny.yaml's, 8 x 3 x 32 = 768 simulation cells x 5 x 30 x 30 x 2 x 2 analysis readings = 13.8 million readings to plan
# expect: config key choices (the readings search's grids): got 13824000 readings in their full factorial
# expect: allowed: at most 10000000 (MAX_FACTORIAL
choices:
  dt_s: {search: [0.02, 0.04, 0.06, 0.08, 0.1, 0.2, 0.3, 0.5]}
  sliding: {search: [slide_excess, slide_all, project]}
  sample_s: {search: [frames, 0.5, 1.0, 2.5, 5.0]}
  d_c_mm: {search: [2, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3, 3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 3.7, 3.8, 3.9, 4, 4.1, 4.2, 4.3, 4.4, 4.5, 4.6, 4.7, 4.8, 4.9]}
  min_exit_s: {search: [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5]}
