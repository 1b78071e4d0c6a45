# schema maxItems
# expect: config key chambers.tri.vertices.0
# expect: got [0.0, 0.0, 1.0]
# expect: allowed: a list with at most 2 items
chambers:
  tri: {shape: polygon, vertices: [[0.0, 0.0, 1.0], [10.0, 0.0], [0.0, 10.0]]}
