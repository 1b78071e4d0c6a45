# issue 23: an analysis key re-analyses the same runs: it cannot "need runs"
# expect: config key choices.d_c_mm.needs: got 'runs'
# expect: allowed: analysis (an analysis key re-analyses the same runs)
choices:
  d_c_mm: {needs: runs}
