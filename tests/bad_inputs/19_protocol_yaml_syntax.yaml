# issue 12 item 11: a YAML syntax error in a protocol names file and line
# expect: config key sensitivity.protocols.broken
# expect: syntax_error.yaml
# expect: line 4, column 9: not valid YAML
sensitivity:
  protocols: {broken: tests/bad_inputs/protocols/syntax_error.yaml}
