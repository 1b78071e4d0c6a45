# a negative D_t
# expect: config key model.D_t_mm2_s: got -0.1
# expect: allowed: a number >= 0
model: {D_t_mm2_s: -0.1}
