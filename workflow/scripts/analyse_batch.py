"""Thin adapter: the analyses of several small runs (one simulation batch's) in one job."""
from replicate import analysis

with open(snakemake.log[0], "w") as log:
    for spec, an, shards, out in zip(snakemake.params.specs, snakemake.params.analyses, snakemake.params.shards, snakemake.output):
        print(analysis.analyse_files(spec, shards, an, out), file=log, flush=True)
