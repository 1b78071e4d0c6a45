# The workflow on a Slurm cluster: `snakemake --profile profiles/slurm fig5` (docs/cluster.md,
# a cluster").  Needs snakemake-executor-plugin-slurm (requirements.txt).  Partition and account
# are the user's, never set here:
#   snakemake --profile profiles/slurm fig5 --default-resources slurm_partition=short slurm_account=myproject
# (or --slurm-no-account where the cluster has none).  Seeds and shard layout come only from the
# config, so a target built here has the metrics of a local build (tests/slurm_ci.sh checks it).
executor: slurm
jobs: 64                      # Slurm jobs in flight at once
latency-wait: 60              # s to wait for an output to appear on a shared file system
retries: 0                    # a failing job is a bug here (deterministic), not bad luck: no retries
printshellcmds: false

# Sized by `python -m replicate.dev.resources results/benchmarks` from a full local build (2-core
# machine): every job is one process on one core; the longest job took 25-26 s (a Pe-sweep point),
# the largest peaks 787-961 MB (measure_target) and 934-944 MB (a sensitivity batch) in two builds.
# runtime = max(5, 4 x the longest job of the rule) minutes, mem_mb = max(1024, 2 x its peak RSS),
# and 3 GB for the two rules near 1 GB: peaks vary by ~20 % from build to build.  Simulation jobs
# ask for a runtime from their rod-steps instead (sim_runtime_min, workflow/rules/common.smk), so
# bigger overrides ask for more.
default-resources:
  runtime: 5                  # minutes
  mem_mb: 1024
  cpus_per_task: 1
set-resources:
  measure_target: {mem_mb: 3072}              # 12 jobs, peak 787-961 MB (fig9's mixture bootstrap)
  sensitivity_reanalysis_a: {mem_mb: 3072, runtime: 10}  # the re-analysis batches read the default runs' frames:
  sensitivity_reanalysis_b: {mem_mb: 3072, runtime: 10}  # peak 934-944 MB; 76 s on the loaded 2-core VM of
  sensitivity_own_a: {mem_mb: 3072, runtime: 10}         # 2026-12-19 (CI beside other builds): 4 x 76 s > 5 min
  sensitivity_own_b: {mem_mb: 3072, runtime: 10}
  sensitivity: {runtime: 10}                  # the study's summary: 83 s there (4 x 83 s > 5 min)
  analyse_experiment: {mem_mb: 2048}          # the study's own runs' batch reads its every-step runs (2 x 10000 s
                                              # at dt 0.005 s since 2026-12-24): peak 579 MB
  sensitivity_dt: {runtime: 10}               # 63 s there
  coarse_step: {runtime: 30, mem_mb: 3072}    # the 20-step coarse-step scan: 403 s, peak 1296 MB (2026-12-24, 2-core VM)
  record_check: {runtime: 30, mem_mb: 4096}   # the record's own check (its reruns in a worktree): 364 s, peak 1457 MB
                                              # in the job itself, its reruns' jobs beside it (2026-12-24, 2-core VM)
  render_movies: {runtime: 10}                # one job for the three movies: 12-20 s on the 2-core machine of the
                                              # earlier builds, 71-89 s on a slower one (2026-12-18): 4 x 89 s > 5 min

# Short jobs in group jobs (one Slurm job each), so the scheduler is not flooded with seconds-long
# jobs: each takes 0.3-6 s (results/benchmarks).
groups:
  analyse_experiment: analyses
  plot_target: plots
  report_section: reports
group-components:
  analyses: 8
  plots: 12
  reports: 6
