# Protocol "search_best": the best reading by calibration of the full-factorial readings search
# (issue 24; `snakemake --cores 2 readings`, results/readings/best_reading.yaml, first run 2026-12-18
# at commit 5c9e187 and summarised in README.md, "Which reading of the paper reproduces it").
# Pre-registered rule: the lowest calibration sum of z^2 in screening 1 over <tau>(Pe 13) and the Pe
# at which <tau> reaches 37 s; it stayed calibrated in screening 2 (0.117).
# Those two claims were used to choose it: its scorecard verdicts on them are not evidence.  Every
# other claim of its scorecard is held out.
# Written here by hand from that summary (the search's output is not a build input of the figures,
# so a figure build never waits for the two-hour search); rerun the search and compare with
# results/readings/best_reading.yaml before trusting it on other code.
# The D_l runs keep config.yaml's length bounds and D_t rule (the screening has no D_l run).
model:
  dt_s: 0.005                 # as the default
  sliding: slide_all          # every constrained step slides along the wall (replicate.dynamics)
  wall_rule: zero_normal      # the literal reading: the velocity component normal to the boundary set to zero
  corner_normal: per_wall     # at a corner, the outward component of each wall crossed removed
analysis:
  sample_interval_s: 0.1      # every frame of the 0.1-s records ("frames" in the search)
  stay_end_rule: min_exit
  min_exit_s: 10.0            # a stay ends only at an exit of at least 10 s
  d_c_mm: 3.5                 # corner region radius (mm)
# Every-frame sampling needs the figures' runs recorded every 0.1 s where config.yaml records them at
# the 1-s analysis interval (a record interval must divide the sampling interval):
targets:
  fig5: {record_interval_s: 0.1}
  fig2d: {record_interval_s: 0.1}
  polygon: {record_interval_s: 0.1}
  corner_angle: {record_interval_s: 0.1}
