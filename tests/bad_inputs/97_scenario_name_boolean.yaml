# issue 23: a scenario key read by YAML as a boolean
# expect: config key scenarios: got True
# expect: allowed: a name of 1-64 characters from [A-Za-z0-9_.-], not starting
scenarios:
  yes: protocols/converged.yaml
