# issue 12 item 1: NaN time step
# expect: config key model.dt_s
# expect: got nan
# expect: allowed: a finite number
model:
  dt_s: .nan
