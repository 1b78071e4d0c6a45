# schema enum inside a list
# expect: config key sensitivity.sliding.0
# expect: got 'bounce'
# expect: allowed: one of
sensitivity:
  sliding: [bounce]
