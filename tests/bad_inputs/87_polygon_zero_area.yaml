# issue 27, item 10: a zero-area polygon was refused as "must be counter-clockwise"
# expect: config key chambers.lshape40: polygon vertices: area 0 mm^2 is zero at the scale of the polygon
# expect: allowed: a polygon that encloses an area
chambers:
  lshape40: {shape: polygon, vertices: [[0.0, 0.0], [20.0, 20.0], [40.0, 40.0]]}
