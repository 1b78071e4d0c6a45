# issue 27, item 10: coordinates of 1e200 overflowed the area check to NaN, which passed
# expect: config key chambers.lshape40: polygon vertices: got a coordinate of 1e+200 mm
# expect: allowed: |x|, |y| <= 1e+06 mm
chambers:
  lshape40: {shape: polygon, vertices: [[0.0, 0.0], [1.0e+200, 0.0], [0.0, 1.0e+200]]}
