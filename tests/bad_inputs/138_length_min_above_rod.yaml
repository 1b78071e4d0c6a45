# l_min_mm above l_r_mm
# expect: config key model.length: got l_min_mm=20.0, l_max_mm=22.5 with l_r_mm=15.0
# expect: allowed: l_min_mm <= l_r_mm <= l_max_mm
model: {length: {l_min_mm: 20.0}}
