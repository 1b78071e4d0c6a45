# lanes above the lane kernel's 4096
# expect: config key targets.fig5.lanes: got 4097
# expect: allowed: a number <= 4096
targets:
  fig5: {lanes: 4097}
