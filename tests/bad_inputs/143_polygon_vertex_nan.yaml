# issue 27, item 10: a vertex coordinate that is no number
# expect: config key chambers.lshape40.vertices.2.0: got nan
# expect: allowed: a finite number
chambers:
  lshape40: {shape: polygon, vertices: [[0, 0], [40, 0], [.nan, 40]]}
