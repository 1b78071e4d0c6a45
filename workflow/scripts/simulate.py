"""Thin adapter: one shard of one experiment -> results/sim/{experiment}/shard{k}.npz."""
from replicate import simio

with open(snakemake.log[0], "w") as log:
    simio.run_shard(
        snakemake.params.spec,
        int(snakemake.wildcards.shard),
        snakemake.output[0],
        log=lambda msg: print(msg, file=log, flush=True),
    )
