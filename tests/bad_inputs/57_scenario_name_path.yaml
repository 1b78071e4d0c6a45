# issue 23: a declared scenario's name becomes a folder under results/scenarios/: no '/', no '..'
# expect: config key scenarios: got '../escape'
# expect: allowed: a name of 1-64 characters from [A-Za-z0-9_.-]
scenarios: {"../escape": protocols/converged.yaml}
