"""Thin adapter: shards of one run -> results/analysis/{akey}.npz (the run under one analysis)."""
from replicate import analysis

line = analysis.analyse_files(
    snakemake.params.spec, snakemake.input.shards, snakemake.params.analysis, snakemake.output[0]
)
with open(snakemake.log[0], "w") as log:
    print(line, file=log)
