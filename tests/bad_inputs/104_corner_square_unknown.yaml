# a figure's chamber is one declared under chambers:
# expect: config key targets.corner_angle.square_chamber: got 'nowhere'
# expect: allowed: one of chambers: ['circle20', 'lshape40', 'square40']
targets:
  corner_angle: {square_chamber: nowhere}
