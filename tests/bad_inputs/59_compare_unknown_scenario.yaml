# issue 23: a scorecard column asked for a scenario that is not declared
# expect: config key compare_scenarios.0: got 'nosuch'
# expect: allowed: one of the scenarios
compare_scenarios: [nosuch]
