# v_r = 0 freezes every rod (D_r = v_r / (Pe l_r) = 0)
# expect: config key model.v_r_mm_s: got 0
# expect: allowed: a number > 0
model: {v_r_mm_s: 0}
