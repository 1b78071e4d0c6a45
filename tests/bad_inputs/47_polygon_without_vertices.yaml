# semantic: a polygon needs vertices
# expect: config key chambers.poly.vertices: missing
# expect: allowed: a list of [x, y] vertices
chambers:
  poly: {shape: polygon}
