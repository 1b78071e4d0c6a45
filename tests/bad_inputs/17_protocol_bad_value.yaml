# issue 12 item 5: a declared scenario's (protocol's) bad value
# expect: config key model.dt_s
# expect: got -1
# expect: allowed: a number > 0 (in scenario 'neg'
scenarios: {neg: tests/bad_inputs/protocols/negative_dt.yaml}
