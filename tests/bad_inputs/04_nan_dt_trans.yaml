# issue 12 item 1: NaN translational diffusion
# expect: config key model.D_t_mm2_s
# expect: got nan
# expect: allowed: a finite number
model:
  D_t_mm2_s: .nan
