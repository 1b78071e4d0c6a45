"""Thin adapter: the analyses of several small experiments (one simulation batch's) in one job."""
from replicate import analysis

with open(snakemake.log[0], "w") as log:
    for spec, out in zip(snakemake.params.specs, snakemake.output):
        shards = [f"results/sim/{spec['name']}/shard{k}.npz" for k in range(spec["n_shards"])]
        print(analysis.analyse_files(spec, shards, snakemake.params.analysis, out), file=log, flush=True)
