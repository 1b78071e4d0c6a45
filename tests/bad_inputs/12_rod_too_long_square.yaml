# issue 12 item 3: a rod that cannot fit the square
# expect: run 'square_pe13' (from experiments.square_pe13)
# expect: a rod of l_r = 15 mm cannot be placed
# expect: allowed: a chamber wider than the rod
chambers:
  square40: {shape: square, size_mm: 10.0}
