# a circle too small for the rod
# expect: run 'circle_r5' (from targets.fig4e): a rod of l_r = 15 mm cannot be placed in its chamber {'shape': 'circle', 'size_mm': 5.0} (longer than the chamber's diamet
# expect: allowed: a chamber wider than the rod, where at least 0.0001 of unifo
targets:
  fig4e: {R_mm: [5.0]}
