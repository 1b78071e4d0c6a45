# issue 27, item 4: a fig6b trajectory longer than its run was cut silently (and still titled "10 min")
# expect: config key targets.fig6b.duration_s: got 5000.0 s
# expect: allowed: at most the 700 s that the run 'circle_pe9.5' records after the burn-in
targets:
  fig6b: {duration_s: 5000.0}
