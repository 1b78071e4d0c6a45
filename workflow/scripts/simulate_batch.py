"""Thin adapter: every shard of several runs (one sensitivity variant's, or a target's small runs) in one job."""
from replicate import shards

with open(snakemake.log[0], "w") as log:
    for spec, paths in zip(snakemake.params.specs, snakemake.params.shards):
        shards.write_spec(spec, paths[0])
        for k, path in enumerate(paths):
            shards.run_shard(spec, k, path, log=lambda msg: print(msg, file=log, flush=True))
