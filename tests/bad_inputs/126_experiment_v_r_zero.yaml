# v_r = 0 freezes every rod of the run
# expect: config key experiments.square_pe13.v_r_mm_s: got 0
# expect: allowed: a number > 0
experiments:
  square_pe13: {v_r_mm_s: 0}
