# issue 12 item 5: a protocol's unknown key
# expect: config key model.dt_ss: unknown key
# expect: allowed keys here
# expect: in protocol 'typo'
sensitivity:
  protocols: {typo: tests/bad_inputs/protocols/unknown_key.yaml}
