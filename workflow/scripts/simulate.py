"""Thin adapter: one shard of one run -> results/sim/{key}/shard{k}.npz (its spec beside it)."""
from replicate import shards
from replicate.runspec import RunSpec

spec = RunSpec.from_dict(snakemake.params.spec)  # the job's params are the spec's dict (its JSON edge)
with open(snakemake.log[0], "w") as log:
    shards.write_spec(spec, snakemake.output[0])
    shards.run_shard(spec, int(snakemake.wildcards.shard), snakemake.output[0],
                     log=lambda msg: print(msg, file=log, flush=True))
