# schema minimum: negative D_t
# expect: config key model.D_t_mm2_s
# expect: got -1.0
# expect: allowed: a number >= 0
model:
  D_t_mm2_s: -1.0
