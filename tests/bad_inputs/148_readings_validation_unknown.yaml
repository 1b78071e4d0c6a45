# a held-out claim the paper does not have
# expect: config key readings.validation: got 'nonsense'
# expect: allowed: a claim id of workflow/paper_values.yaml
readings: {validation: [nonsense]}
