# issue 12 item 11: a YAML syntax error in a declared scenario (protocol) names file and line
# expect: config key scenarios.broken
# expect: syntax_error.yaml
# expect: line 4, column 9: not valid YAML
scenarios: {broken: tests/bad_inputs/protocols/syntax_error.yaml}
