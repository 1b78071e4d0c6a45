# issue 39, item 4: a misspelt scenario name with no override would build config.yaml's reading under it
# expect: config key scenario: got 'convergd'
# expect: allowed: a declared scenario or a new name not one letter or two
# expect: did you mean 'converged'?
scenario: convergd
