# Scenario family_fine_coarser_long: the representative of the readings family "fine step, coarser sampling, long minimum exit"
# (replicate.records.families; written from workflow/records/readings.json,
# searched at fb600e4, recorded at cab112b).  Rule fixed before looking: among the
# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration
# claims are not evidence, every other claim of its scorecard is held out.
# Regenerate: python -m replicate.records.families --write
# Reading: dt 0.01 s (0.0012 l_r/v_r), slide_all, zero_normal/per_wall, sampling 2.5 s, minimum exit 10 s, d_c 4 mm
analysis:
  d_c_mm: 4.0
  min_exit_s: 10.0
  sample_interval_s: 2.5
  stay_end_rule: min_exit
model:
  corner_normal: per_wall
  dt_s: 0.01
  head_rule_realisation: exact
  sliding: slide_all
  wall_rule: zero_normal
targets:
  corner_angle:
    record_interval_s: 0.1
  fig2d:
    record_interval_s: 0.1
  fig5:
    record_interval_s: 0.1
  polygon:
    record_interval_s: 0.1
