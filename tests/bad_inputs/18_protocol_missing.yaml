# issue 12 item 5: a declared scenario (protocol) file that does not exist
# expect: config key scenarios.gone
# expect: got 'protocols/gone.yaml'
# expect: no such file
scenarios: {gone: protocols/gone.yaml}
