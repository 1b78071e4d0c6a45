# schema maxItems
# expect: config key sensitivity.length_bounds_si_mm
# expect: got [10.0, 15.0, 20.0]
# expect: allowed: a list with at most 2 items
sensitivity:
  length_bounds_si_mm: [10.0, 15.0, 20.0]
