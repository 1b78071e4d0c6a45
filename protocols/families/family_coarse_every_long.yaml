# Scenario family_coarse_every_long: the representative of the readings family "coarse step, every-frame sampling, long minimum exit"
# (replicate.records.families; written from workflow/records/readings.json,
# searched at fb600e4, recorded at cab112b).  Rule fixed before looking: among the
# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration
# claims are not evidence, every other claim of its scorecard is held out.
# Regenerate: python -m replicate.records.families --write
# Reading: dt 1 s (0.12 l_r/v_r), project, zero_normal/per_wall, sampling 1 s, minimum exit 5 s, d_c 3.5 mm
analysis:
  d_c_mm: 3.5
  min_exit_s: 5.0
  sample_interval_s: 1.0
  stay_end_rule: min_exit
experiments:
  circle_pe9.5:
    record_interval_s: 1.0
  square_pe13:
    record_interval_s: 1.0
  square_pe13_dl:
    record_interval_s: 1.0
model:
  corner_normal: per_wall
  dt_s: 1.0
  head_rule_realisation: exact
  sliding: project
  wall_rule: zero_normal
targets:
  corner_angle:
    vertex:
      record_interval_s: 1.0
  fig4d:
    duration_s: 600.0
  fig4e:
    record_interval_s: 1.0
  fig7:
    record_interval_s: 1.0
  movies:
    frame_interval_s: 1.0
