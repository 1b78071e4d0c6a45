# semantic: a polygon must be simple
# expect: config key chambers.bow
# expect: not simple
chambers:
  bow: {shape: polygon, vertices: [[0, 0], [10, 10], [10, 0], [0, 10]]}
