# semantic: l_min <= l_r <= l_max
# expect: config key model.length
# expect: got l_min_mm=16.0
# expect: allowed: l_min_mm <= l_r_mm <= l_max_mm
model:
  length: {l_min_mm: 16.0}
