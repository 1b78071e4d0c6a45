# schema enum of chamber shapes
# expect: config key chambers.tri.shape
# expect: got 'triangle'
# expect: allowed: one of 'circle', 'square', 'lshape', 'polygon'
chambers:
  tri: {shape: triangle, size_mm: 3}
