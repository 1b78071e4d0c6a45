# issue 27, item 4: fig5 (and fig7, which uses its sweep) built in a circle: refused
# expect: run 'sweep_pe4' of targets.fig5 (sweep): got 'sweep_pe4', a run in a circle chamber
# expect: allowed: a run in a square chamber
targets:
  fig5: {chamber: circle20}
