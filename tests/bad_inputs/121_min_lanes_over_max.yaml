# readings.refine: min_lanes above max_lanes
# expect: config key readings.refine.min_lanes: got 64
# expect: allowed: at most readings.refine.max_lanes=8
readings:
  refine: {min_lanes: 64, max_lanes: 8}
