# schema maximum
# expect: config key model.dt_s
# expect: got 11
# expect: allowed: a number <= 10
model:
  dt_s: 11
