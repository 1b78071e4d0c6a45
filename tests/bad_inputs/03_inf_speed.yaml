# issue 12 item 1: infinite speed
# expect: config key model.v_r_mm_s
# expect: got inf
# expect: allowed: a finite number
model:
  v_r_mm_s: .inf
