# issue 12 item 5: a declared scenario's (protocol's) unknown key
# expect: config key model.dt_ss: unknown key
# expect: allowed keys here
# expect: in scenario 'typo'
scenarios: {typo: tests/bad_inputs/protocols/unknown_key.yaml}
