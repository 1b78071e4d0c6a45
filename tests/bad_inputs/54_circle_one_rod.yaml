# semantic: the circle of the sensitivity study needs two rods
# expect: config key sensitivity.circle_lanes
# expect: 1 x circle_lanes=1 rods
# expect: allowed: at least 2 rods
sensitivity:
  circle_n_shards: 1
  circle_lanes: 1
