# a search value the key does not accept (a null length-bounds pair)
# expect: config key choices.length_bounds_mm.search: got None
# expect: allowed: a value of type object
choices:
  length_bounds_mm: {search: [null]}
