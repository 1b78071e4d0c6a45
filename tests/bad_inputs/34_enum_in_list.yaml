# schema enum inside a list (an alternative of an open choice, checked against its key's schema)
# expect: config key choices.sliding.values (sliding_bounce)
# expect: got 'bounce'
# expect: allowed: one of
choices:
  sliding: {values: [bounce]}
