# issue 39, item 11: a value given twice in a search grid (2 and 2.0 are one value) was evaluated twice
# expect: config key choices.d_c_mm.search: got 3.0 twice
# expect: allowed: each value once
choices:
  d_c_mm: {search: [2.0, 3, 3.0]}
