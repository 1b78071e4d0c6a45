# issue 12 item 5: a declared scenario (protocol) may set model, analysis and targets only (issue 23: targets,
# for a figure's record interval)
# expect: config key scenarios.wide
# expect: may set only the sections 'model', 'analysis', 'targets'
# expect: got ['seed']
scenarios: {wide: tests/bad_inputs/protocols/other_section.yaml}
