# a time step above 10 s
# expect: config key model.dt_s: got 10.5
# expect: allowed: a number <= 10
model: {dt_s: 10.5}
