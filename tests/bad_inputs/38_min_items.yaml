# schema minItems
# expect: config key targets.fig5.Pe
# expect: got []
# expect: allowed: a list with at least 1 items
targets:
  fig5: {Pe: []}
