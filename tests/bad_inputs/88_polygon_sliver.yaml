# issue 27, item 10: a 40 x 0.01 mm sliver froze the rod on 45 % of its steps; refused by its placement share
# (a parallelogram with 40 mm walls, 0.01 mm thick: since issue 39 a rectangle's 0.01 mm walls are refused
# first by the corner radius check, case 100)
# expect: run 'lshape40_pe13' (from targets.polygon): a rod of l_r = 15 mm cannot be placed
# expect: at least 0.0001 of uniform placements fit
chambers:
  lshape40: {shape: polygon, vertices: [[0.0, 0.0], [40.0, 0.0], [80.0, 0.01], [40.0, 0.01]]}
