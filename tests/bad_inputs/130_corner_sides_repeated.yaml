# a repeated polygon is one run analysed twice
# expect: config key targets.corner_angle.sides: got [4, 4]
# expect: allowed: a list without repeated values (each value is one run or one
targets:
  corner_angle: {sides: [4, 4]}
