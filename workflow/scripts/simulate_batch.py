"""Thin adapter: every shard of several experiments (one sensitivity variant's runs) in one job."""
from replicate import simio

with open(snakemake.log[0], "w") as log:
    for spec in snakemake.params.specs:
        for k in range(spec["n_shards"]):
            simio.run_shard(spec, k, f"results/sim/{spec['name']}/shard{k}.npz", log=lambda msg: print(msg, file=log, flush=True))
