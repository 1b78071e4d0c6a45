# Protocol "converged": the default choices with a 4x smaller time step (dt = 0.0025 s).
# Rationale: the paper does not state dt; a replication must show that its numbers are those of
# the dt -> 0 limit.  Use as `snakemake --configfile protocols/converged.yaml ...` or read its
# column in results/scorecard.md.
model:
  dt_s: 0.0025
