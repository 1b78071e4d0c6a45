# Scenario family_moderate_coarser_long: the representative of the readings family "moderate step, coarser sampling, long minimum exit"
# (replicate.records.families; written from workflow/records/readings.json,
# searched at fb600e4, recorded at cab112b).  Rule fixed before looking: among the
# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration
# claims are not evidence, every other claim of its scorecard is held out.
# Regenerate: python -m replicate.records.families --write
# Reading: dt 0.5 s (0.058 l_r/v_r), slide_all, zero_normal/vertex, sampling 1 s, minimum exit 5 s, d_c 2 mm
analysis:
  d_c_mm: 2.0
  min_exit_s: 5.0
  sample_interval_s: 1.0
  stay_end_rule: min_exit
experiments:
  circle_pe9.5:
    record_interval_s: 0.5
  square_pe13:
    record_interval_s: 0.5
  square_pe13_dl:
    record_interval_s: 0.5
model:
  corner_normal: vertex
  dt_s: 0.5
  head_rule_realisation: exact
  sliding: slide_all
  wall_rule: zero_normal
targets:
  corner_angle:
    vertex:
      record_interval_s: 0.5
  fig4d:
    duration_s: 300.0
  fig4e:
    record_interval_s: 0.5
  fig7:
    record_interval_s: 0.5
  movies:
    frame_interval_s: 0.5
