# issue 27, item 5: fig4d's frame interval (duration / 600) was never checked and failed in the job
# expect: config key targets.fig4d.duration_s: got 100.0
# expect: allowed: 600 x a whole multiple of model.dt_s=0.005
targets:
  fig4d: {duration_s: 100.0}
