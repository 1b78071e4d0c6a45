"""Thin adapter: every shard of several runs (one sensitivity variant's, or a target's small runs) in one job."""
from replicate import shards
from replicate.runspec import RunSpec

with open(snakemake.log[0], "w") as log:
    for d, paths in zip(snakemake.params.specs, snakemake.params.shards):
        spec = RunSpec.from_dict(d)  # the job's params are the specs' dicts (their JSON edge)
        shards.write_spec(spec, paths[0])
        for k, path in enumerate(paths):
            shards.run_shard(spec, k, path, log=lambda msg: print(msg, file=log, flush=True))
