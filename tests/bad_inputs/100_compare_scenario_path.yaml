# issue 23: a scenario to compare is one declared, never a path
# expect: config key compare_scenarios.0: got '../x'
# expect: allowed: one of the scenarios ['bodylength_exit', 'converged', 'family_coarse_coarser_any'
compare_scenarios: ["../x"]
