# issue 27, item 5: a circle of R = 7.5001 mm for a 15-mm rod: refused before any job, not after 100,000 tries
# expect: run 'circle_pe9.5' (from experiments.circle_pe9.5)
# expect: a rod of l_r = 15 mm cannot be placed
chambers:
  circle20: {shape: circle, size_mm: 7.5001}
