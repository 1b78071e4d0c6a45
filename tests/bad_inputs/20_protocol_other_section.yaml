# issue 12 item 5: a protocol may set model and analysis only
# expect: config key sensitivity.protocols.wide
# expect: may set only the sections 'model' and 'analysis'
# expect: got ['seed']
sensitivity:
  protocols: {wide: tests/bad_inputs/protocols/other_section.yaml}
