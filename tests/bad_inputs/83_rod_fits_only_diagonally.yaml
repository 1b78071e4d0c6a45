# issue 27, item 5: a 10.61-mm square is longer than the rod along its diagonal only: it passed the length
# check and failed after 100,000 placement tries in the job; now refused by its placement share
# expect: run 'square_pe13' (from experiments.square_pe13)
# expect: both ends inside in only 0 of uniform placements
# expect: at least 0.0001 of uniform placements fit
chambers:
  square40: {shape: square, size_mm: 10.61}
