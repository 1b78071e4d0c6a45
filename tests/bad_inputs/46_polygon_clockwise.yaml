# semantic: polygon vertices counter-clockwise
# expect: config key chambers.cw
# expect: counter-clockwise
chambers:
  cw: {shape: polygon, vertices: [[0, 0], [0, 30], [30, 30], [30, 0]]}
