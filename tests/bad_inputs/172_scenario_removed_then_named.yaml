# issue 51: a scenario removed with null and then named was a KeyError traceback (docs/usage.md: refused by name)
# expect: config key scenario: got 'family_coarse_every_any'
# expect: allowed: a scenario your overrides do not remove
scenarios: {family_coarse_every_any: null}
scenario: family_coarse_every_any
