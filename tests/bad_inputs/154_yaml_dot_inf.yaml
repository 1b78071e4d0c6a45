# YAML's .inf is no time step
# expect: config key model.dt_s: got inf
# expect: allowed: a finite number
model: {dt_s: .inf}
