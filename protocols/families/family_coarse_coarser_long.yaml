# Scenario family_coarse_coarser_long: the representative of the readings family "coarse step, coarser sampling, long minimum exit"
# (replicate.records.families; written from workflow/records/readings.json,
# searched at fb600e4, recorded at cab112b).  Rule fixed before looking: among the
# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration
# claims are not evidence, every other claim of its scorecard is held out.
# Regenerate: python -m replicate.records.families --write
# Reading: dt 0.86207 s (0.1 l_r/v_r), slide_excess, zero_normal/vertex/single, sampling 2.586 s, minimum exit 10 s, d_c 2 mm
analysis:
  d_c_mm: 2.0
  min_exit_s: 10.0
  sample_interval_s: 2.58621
  stay_end_rule: min_exit
experiments:
  circle_pe9.5:
    record_interval_s: 0.86207
    shard_duration_s: 1400.00168
  square_pe13:
    record_interval_s: 0.86207
    shard_duration_s: 12600.01512
  square_pe13_dl:
    record_interval_s: 0.86207
    shard_duration_s: 12600.01512
model:
  corner_normal: vertex
  dt_s: 0.86207
  head_rule_realisation: single_correction
  sliding: slide_excess
  wall_rule: zero_normal
targets:
  corner_angle:
    noise:
      shard_duration_s: 2200.00264
    record_interval_s: 0.86207
    shard_duration_s:
    - 1700.00204
    - 2200.00264
    - 3200.00384
    - 6000.0072
    vertex:
      duration_s: 300.00036
      record_interval_s: 0.86207
  corner_escapes:
    default_Dt_duration_s: 300.00036
  fig2d:
    record_interval_s: 0.86207
    shard_duration_s: 2600.00312
  fig4d:
    duration_s: 517.242
  fig4e:
    record_interval_s: 0.86207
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
    record_interval_s: 0.86207
  fig7:
    duration_s: 600.00072
    record_interval_s: 0.86207
  movies:
    frame_interval_s: 0.86207
  polygon:
    duration_s: 600.00072
    record_interval_s: 0.86207
    shard_duration_s: 4200.00504
