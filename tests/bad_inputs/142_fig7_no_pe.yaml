# fig7 without a Pe
# expect: config key targets.fig7.Pe: got []
# expect: allowed: a list with at least 1 items
targets:
  fig7: {Pe: []}
