# schema additionalProperties at the top level
# expect: config key modle: unknown key
# expect: allowed keys here
# expect: 'model'
modle:
  dt_s: 0.001
