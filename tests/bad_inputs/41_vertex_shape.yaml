# schema items of a polygon
# expect: config key chambers.tri.vertices.1
# expect: got [1]
# expect: allowed: a list with at least 2 items
chambers:
  tri: {shape: polygon, vertices: [[0, 0], [1], [0, 1]]}
