# an unknown contact rule
# expect: config key analysis.contact_rule: got 'nearest'
# expect: allowed: one of 'within_db', 'boundary_region', 'head_rule'
analysis: {contact_rule: nearest}
