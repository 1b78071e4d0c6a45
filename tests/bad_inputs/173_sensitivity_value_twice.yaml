# issue 51: a sensitivity value given twice was accepted and its variant ran twice
# expect: config key choices.d_c_mm.values: got 2.0 twice
# expect: allowed: each value once
choices: {d_c_mm: {values: [2.0, 2.0]}}
