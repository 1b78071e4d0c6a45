# a search dimension without a value
# expect: config key choices.dt_s.search: got []
# expect: allowed: a list with at least 1 items
choices:
  dt_s: {search: []}
