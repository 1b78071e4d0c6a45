# schema additionalProperties
# expect: config key model.D_rr: unknown key
# expect: allowed keys here
# expect: 'dt_s'
model:
  D_rr: 1.0
