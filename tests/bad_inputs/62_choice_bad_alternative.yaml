# issue 23: an alternative of an open choice is checked against its key's schema
# expect: config key choices.sliding.values (sliding_sideways): got 'sideways'
# expect: allowed: one of 'slide_excess', 'slide_all', 'project'
choices:
  sliding: {values: [sideways]}
