"""Thin adapter: shards of one experiment -> results/analysis/{experiment}.npz."""
from replicate import analysis

line = analysis.analyse_files(snakemake.params.spec, snakemake.input.shards, snakemake.params.analysis, snakemake.output[0])
with open(snakemake.log[0], "w") as log:
    print(line, file=log)
