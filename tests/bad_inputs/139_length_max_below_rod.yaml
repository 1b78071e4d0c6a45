# l_max_mm below l_r_mm
# expect: config key model.length: got l_min_mm=7.5, l_max_mm=10.0 with l_r_mm=15.0
# expect: allowed: l_min_mm <= l_r_mm <= l_max_mm
model: {length: {l_max_mm: 10.0}}
