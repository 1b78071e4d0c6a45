# issue 39, item 9: a name of one repeated letter passed the checker and then stopped Snakemake with a PeriodicWildcardError
# expect: config key scenarios: got 'pppppppppppppppppppppppppppppppppppppppp'
# expect: allowed: a name that does not end in one substring repeated 20 times or more
scenarios:
  pppppppppppppppppppppppppppppppppppppppp: protocols/converged.yaml
