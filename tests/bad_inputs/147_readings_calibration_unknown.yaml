# a calibration claim the paper does not have
# expect: config key readings.calibration: got 'nonsense'
# expect: allowed: a claim id of workflow/paper_values.yaml
readings: {calibration: [nonsense]}
