# Scenario family_coarse_coarser_any: the representative of the readings family "coarse step, coarser sampling, any exit"
# (replicate.records.families; written from workflow/records/readings.json,
# searched at fb600e4, recorded at cab112b).  Rule fixed before looking: among the
# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration
# claims are not evidence, every other claim of its scorecard is held out.
# Regenerate: python -m replicate.records.families --write
# Reading: dt 2 s (0.23 l_r/v_r), slide_all, zero_normal/per_wall/single, sampling 6 s, any exit, d_c 2 mm
analysis:
  d_c_mm: 2.0
  min_exit_s: 0.0
  sample_interval_s: 6.0
  stay_end_rule: min_exit
experiments:
  circle_pe9.5:
    record_interval_s: 2.0
  square_pe13:
    record_interval_s: 2.0
  square_pe13_dl:
    record_interval_s: 2.0
model:
  corner_normal: per_wall
  dt_s: 2.0
  head_rule_realisation: single_correction
  sliding: slide_all
  wall_rule: zero_normal
targets:
  corner_angle:
    record_interval_s: 2.0
    vertex:
      record_interval_s: 2.0
  fig2d:
    record_interval_s: 2.0
  fig4d:
    duration_s: 1200.0
  fig4e:
    record_interval_s: 2.0
  fig5:
    record_interval_s: 2.0
  fig7:
    record_interval_s: 2.0
  movies:
    frame_interval_s: 2.0
  polygon:
    record_interval_s: 2.0
