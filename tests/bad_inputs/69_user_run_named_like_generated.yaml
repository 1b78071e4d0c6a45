# issue 27, item 3: a user run named like a generated one (fig5's sweep_pe60) with other settings is
# refused, never replaced by the generated run
# expect: run 'sweep_pe60': asked for by experiments.sweep_pe60 and by targets.fig5 with other settings
# expect: allowed: distinct run names
experiments:
  sweep_pe60: {chamber: circle20, Pe: 60.0, length_fluctuations: false, n_shards: 1, lanes: 2, shard_duration_s: 1000.0,
               record_interval_s: 1.0}
targets:
  fig6b: {roles: {run: sweep_pe60}}
