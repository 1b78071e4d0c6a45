"""Thin adapter: one shard of one run -> results/sim/{key}/shard{k}.npz (its spec beside it)."""
from replicate import shards

with open(snakemake.log[0], "w") as log:
    shards.write_spec(snakemake.params.spec, snakemake.output[0])
    shards.run_shard(
        snakemake.params.spec,
        int(snakemake.wildcards.shard),
        snakemake.output[0],
        log=lambda msg: print(msg, file=log, flush=True),
    )
