# Protocol "converged": the default choices with a 4x smaller time step (dt = 0.00125 s).
# Rationale: the paper does not state dt, and with noise the wall rule converges slowly in dt
# (config.yaml, model.dt_s); a replication must show that its verdicts are those of the dt -> 0
# limit.  Use as `snakemake --configfile protocols/converged.yaml ...` or read its column in
# results/scorecard.md.
model:
  dt_s: 0.00125
