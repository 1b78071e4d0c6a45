# issue 27, item 6: corner_angle.sides: [5.0] crashed at parse time
# expect: config key targets.corner_angle.sides.0: got 5.0
# expect: allowed: a value of type integer
targets:
  corner_angle: {sides: [5.0]}
