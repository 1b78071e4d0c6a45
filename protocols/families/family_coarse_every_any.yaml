# Scenario family_coarse_every_any: the representative of the readings family "coarse step, every-frame sampling, any exit"
# (replicate.records.families; written from workflow/records/readings.json,
# searched at fb600e4, recorded at cab112b).  Rule fixed before looking: among the
# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration
# claims are not evidence, every other claim of its scorecard is held out.
# Regenerate: python -m replicate.records.families --write
# Reading: dt 1.72414 s (0.2 l_r/v_r), project, zero_normal/vertex, sampling 1.724 s, any exit, d_c 4 mm
analysis:
  d_c_mm: 4.0
  min_exit_s: 0.0
  sample_interval_s: 1.72414
  stay_end_rule: min_exit
experiments:
  circle_pe9.5:
    record_interval_s: 1.72414
    shard_duration_s: 1400.00168
  square_pe13:
    record_interval_s: 1.72414
    shard_duration_s: 12600.01512
  square_pe13_dl:
    record_interval_s: 1.72414
    shard_duration_s: 12600.01512
model:
  corner_normal: vertex
  dt_s: 1.72414
  head_rule_realisation: exact
  sliding: project
  wall_rule: zero_normal
targets:
  corner_angle:
    noise:
      shard_duration_s: 2200.00264
    record_interval_s: 1.72414
    shard_duration_s:
    - 1700.00204
    - 2200.00264
    - 3200.00384
    - 6000.0072
    vertex:
      duration_s: 300.00036
      record_interval_s: 1.72414
  corner_escapes:
    default_Dt_duration_s: 300.00036
  fig2d:
    record_interval_s: 1.72414
    shard_duration_s: 2600.00312
  fig4d:
    duration_s: 1034.484
  fig4e:
    record_interval_s: 1.72414
    shard_duration_s: 1400.00168
  fig5:
    durations_by_pe:
      shard_duration_s:
      - 5150.00618
      - 5150.00618
      - 5150.00618
      - 7650.00918
      - 12600.01512
      - 15150.01818
      - 20150.02418
      - 32650.03918
      - 42650.05118
      - 57650.06918
      - 75150.09018
      - 102650.12318
      - 135150.16218
    record_interval_s: 1.72414
  fig7:
    duration_s: 600.00072
    record_interval_s: 1.72414
  movies:
    frame_interval_s: 1.72414
  polygon:
    duration_s: 600.00072
    record_interval_s: 1.72414
    shard_duration_s: 4200.00504
