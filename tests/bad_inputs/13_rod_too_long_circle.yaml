# issue 12 item 3: a rod that cannot fit a fig4e circle
# expect: run 'circle_r5' (from targets.fig4e)
# expect: a rod of l_r = 15 mm cannot be placed
# expect: allowed: a chamber wider than the rod
targets:
  fig4e: {R_mm: [5]}
