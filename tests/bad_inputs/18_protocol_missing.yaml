# issue 12 item 5: a protocol file that does not exist
# expect: config key sensitivity.protocols.gone
# expect: got 'protocols/gone.yaml'
# expect: no such file
sensitivity:
  protocols: {gone: protocols/gone.yaml}
