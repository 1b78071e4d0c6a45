# YAML's ~ is null: no time step
# expect: config key model.dt_s: got None
# expect: allowed: a value of type number
model: {dt_s: ~}
