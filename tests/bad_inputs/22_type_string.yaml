# schema type: a string for a number
# expect: config key model.dt_s
# expect: got 'small'
# expect: allowed: a value of type number
model:
  dt_s: small
