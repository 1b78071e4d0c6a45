# schema type: a number for a section
# expect: config key analysis
# expect: got 3
# expect: allowed: a value of type object
analysis: 3
