# WITHDRAWN (issue 24): the first readings search's answer, from a design that visited 16 of 60 of its own
# (dt, sliding, wall rule) cells with 2 rods a reading.  The full-factorial search (snakemake --cores 2
# readings) writes its own best reading to results/readings/best_reading.yaml; this file is the record.
# Best reading of the first readings search: leader3/a0 (calibration sum z^2 = 0.00284).
# Its step (dt = 4 s = 0.46 l_r/v_r) makes this match a numerical artefact of the discretisation (results/readings/summary.md);
# kept as the search's pre-registered answer (lowest calibration score after refinement), shown as a scorecard column.
# Found by: snakemake --cores 2 readings   (config.yaml readings: section), with the code of the commit that adds this file
analysis:
  d_c_mm: 2.0957781430333853
  min_exit_s: 3.168514659628272
  psi_fit: moments
  sample_interval_s: 4.0
  stay_end_rule: min_exit
  tau_fit: ml
model:
  dt_follows_length: true
  dt_s: 4.0
  length:
    l_max_mm: 20.0
    l_min_mm: 10.0
  sliding: project
  wall_rule: zero_normal
