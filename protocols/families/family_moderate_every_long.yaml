# Scenario family_moderate_every_long: the representative of the readings family "moderate step, every-frame sampling, long minimum exit"
# (replicate.records.families; written from workflow/records/readings.json,
# searched at fb600e4, recorded at cab112b).  Rule fixed before looking: among the
# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration
# claims are not evidence, every other claim of its scorecard is held out.
# Regenerate: python -m replicate.records.families --write
# Reading: dt 0.1 s (0.012 l_r/v_r), slide_all, excess, sampling 0.1 s, minimum exit 5 s, d_c 3 mm
analysis:
  d_c_mm: 3.0
  min_exit_s: 5.0
  sample_interval_s: 0.1
  stay_end_rule: min_exit
model:
  corner_normal: vertex
  dt_s: 0.1
  head_rule_realisation: exact
  sliding: slide_all
  wall_rule: excess
targets:
  corner_angle:
    record_interval_s: 0.1
  fig2d:
    record_interval_s: 0.1
  fig5:
    record_interval_s: 0.1
  movies:
    frame_interval_s: 0.3
  polygon:
    record_interval_s: 0.1
