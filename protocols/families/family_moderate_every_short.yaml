# Scenario family_moderate_every_short: the representative of the readings family "moderate step, every-frame sampling, short minimum exit"
# (replicate.records.families; written from workflow/records/readings.json,
# searched at fb600e4, recorded at cab112b).  Rule fixed before looking: among the
# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration
# claims are not evidence, every other claim of its scorecard is held out.
# Regenerate: python -m replicate.records.families --write
# Reading: dt 0.2 s (0.023 l_r/v_r), slide_all, excess, sampling 0.2 s, minimum exit 2.5 s, d_c 3.5 mm
analysis:
  d_c_mm: 3.5
  min_exit_s: 2.5
  sample_interval_s: 0.2
  stay_end_rule: min_exit
experiments:
  circle_pe9.5:
    record_interval_s: 0.2
  square_pe13:
    record_interval_s: 0.2
  square_pe13_dl:
    record_interval_s: 0.2
model:
  corner_normal: vertex
  dt_s: 0.2
  head_rule_realisation: exact
  sliding: slide_all
  wall_rule: excess
targets:
  corner_angle:
    record_interval_s: 0.2
    vertex:
      record_interval_s: 0.2
  fig2d:
    record_interval_s: 0.2
  fig4d:
    duration_s: 120.0
  fig4e:
    record_interval_s: 0.2
  fig5:
    record_interval_s: 0.2
  fig7:
    record_interval_s: 0.2
  movies:
    frame_interval_s: 0.4
  polygon:
    record_interval_s: 0.2
