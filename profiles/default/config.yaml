# The workflow profile Snakemake reads by itself (profiles/default/, beside the Snakefile): every run of
# this workflow prints the short progress view of the replicate logger (src/snakemake_logger_plugin_replicate,
# issue 52) instead of every job's block.  Snakemake's own view: `--workflow-profile none`, or
# REPLICATE_SNAKEMAKE_LOG=full in the environment; a dry run (-n) always shows it.  (docs/usage.md)
logger: [replicate]
