# a figure's chamber is one declared under chambers:
# expect: config key targets.polygon.chamber: got 'nowhere'
# expect: allowed: one of the chambers ['circle20', 'lshape40', 'square40']
targets:
  polygon: {chamber: nowhere}
