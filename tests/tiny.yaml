# A tiny configuration for workflow tests: same structure as config.yaml, seconds of compute.
# Deep-merged over config.yaml with --configfile.
experiments:
  square_pe13: {n_shards: 2, lanes: 1, shard_duration_s: 1500.0}
  square_pe13_dl: {n_shards: 1, lanes: 2, shard_duration_s: 1500.0}
  circle_pe9.5: {n_shards: 1, lanes: 2, shard_duration_s: 800.0}
analysis:
  burn_in_s: 100.0
  bootstrap_resamples: 200
  stay_resamples: 200
targets:
  fig4e: {R_mm: [15.0, 20.0], n_shards: 1, lanes: 2, shard_duration_s: 800.0}
  fig5: {Pe: [4.0, 13.0, 60.0], n_shards: 1, lanes: 2, shard_duration_s: 2000.0}
  fig7: {Pe: [60.0, 13.0, 1.0], duration_s: 300.0}
  fig2d: {n_shards: 1, lanes: 2, shard_duration_s: 1000.0}
sensitivity:
  Pe: [13.0, 60.0]
  shard_duration_s: 1500.0
  fine_shard_duration_s: 500.0
  circle_shard_duration_s: 800.0
choices:                # the sensitivity study's alternatives (values) and the readings search's grids (search)
  dt_s: {values: [0.02], search: [0.5]}
  sliding: {values: [project], search: [slide_excess]}
  wall_rule: {values: [zero_normal], search: [excess, zero_normal]}
  sample_s: {values: [0.01, 2.5], search: [frames, 2.5]}
  d_c_mm: {values: [2.0], search: [3.0]}
  min_exit_s: {values: [2.5], search: [0.0, 0.5, 2.5]}   # 0.5 s at 0.5-s frames: any exit (merged)
  contact_rule: {values: []}
  tau_fit: {values: [loglinear]}
  psi_fit: {values: []}
  tau_bin_s: {values: []}
  psi_bin_rad: {values: []}
readings:               # 3 cells (excess, zero_normal with either corner normal) x 4 distinct analyses
  screening: {repeats: 2, lanes: 2, shard_duration_s: 1000.0, bootstrap_resamples: 100, topup_max_rod_steps: 4000.0}
  calibrated_score: 1.0e+9   # every reading "calibrates": the refinement runs end to end
  refine: {min_lanes: 2, max_lanes: 2, shard_duration_s: 1000.0}
  runs: {Pe: [13.0, 60.0]}
# the coarse-step scan at a toy size (issue 53: at config.yaml's 3 readings x 20 steps x 4 Pe x 32 rods x 20000 s
# it was 333 s of the tiny readings target, the suite's longest test): the same code, three steps, two rods
coarse_step: {rods: 2, duration_s: 400.0, resamples: 50, dt_s: {low: 1.0, high: 4.0, steps: 3}}
