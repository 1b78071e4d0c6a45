"""Thin adapter: one screening job's first-stage rows, the stays it kept and its cells' top-up runs
(made by simulate_rod) -> its final rows (readings above max_rel_se evaluated again)."""
import json

from replicate import readings, simio

cfg, group, topups, shards = (
    snakemake.params.cfg,
    snakemake.params.group,
    snakemake.params.topups,
    snakemake.params.shards,
)
rows = json.load(open(snakemake.input.rows))
kept = simio.load_npz(snakemake.input.stays)
with open(snakemake.log[0], "w") as log:
    loaded = {e: [simio.load_npz(p) for p in paths] for e, paths in shards.items()}
    rows = readings.rescreen(cfg, group, rows, kept, topups, loaded, log=lambda m: print(m, file=log, flush=True))
simio.save_json(snakemake.output[0], rows)
