# Today's defaults, explicit: `snakemake --profile profiles/local all_figures` is
# `snakemake --cores 2 all_figures`.  (docs/cluster.md)
cores: 2            # the 2-core machine the workflow is measured on; any --cores N overrides it
