# issue 12 item 5: a declared scenario (protocol) may set model and analysis only
# expect: config key scenarios.wide
# expect: may set only the sections 'model' and 'analysis'
# expect: got ['seed']
scenarios: {wide: tests/bad_inputs/protocols/other_section.yaml}
