"""Thin adapter: shards of one experiment -> results/analysis/{experiment}.npz."""
import json

import numpy as np

from replicate import analysis, simio

shards = [simio.load_npz(p) for p in snakemake.input.shards]
out = analysis.analyse_experiment(snakemake.params.spec, shards, snakemake.params.analysis)
metas = [simio.shard_meta(d) for d in shards]
out["shard_meta"] = np.array(json.dumps(metas))
simio.save_npz(snakemake.output[0], **out)
with open(snakemake.log[0], "w") as log:
    print(f"{len(shards)} shards, {int(out['n_frames'].sum())} sampled frames, {len(out['stay_tau'])} corner stays", file=log)
