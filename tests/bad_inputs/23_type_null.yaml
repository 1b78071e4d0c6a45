# schema type: null for a number
# expect: config key model.dt_s
# expect: got None
# expect: allowed: a value of type number
model:
  dt_s: null
