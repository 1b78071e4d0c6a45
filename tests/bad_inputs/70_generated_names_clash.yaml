# issue 27, item 3: two Pe values that format alike name one run: refused, not analysed twice
# expect: run 'sweep_pe13': asked for by targets.fig5 and by targets.fig5 with other settings
# expect: model.D_r
targets:
  fig5: {Pe: [4.0, 13.0, 13.0000001, 60.0]}
