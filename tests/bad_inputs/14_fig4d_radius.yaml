# issue 12 item 3: fig4d needs R > l_r/2
# expect: config key targets.fig4d.R_mm
# expect: got 5.0
# expect: allowed: a radius > l_r/2 = 7.5 mm
targets:
  fig4d: {R_mm: 5.0}
