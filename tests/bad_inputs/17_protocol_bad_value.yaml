# issue 12 item 5: a protocol's bad value
# expect: config key model.dt_s
# expect: got -1
# expect: allowed: a number > 0 (in protocol 'neg'
sensitivity:
  protocols: {neg: tests/bad_inputs/protocols/negative_dt.yaml}
