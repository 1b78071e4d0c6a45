# issue 23: a scenario name of 65 characters (a folder under results/scenarios/, 64 at most)
# expect: config key scenarios: got 'sssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssss'
# expect: allowed: a name of 1-64 characters from [A-Za-z0-9_.-], not starting
scenarios:
  sssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssss: protocols/converged.yaml
