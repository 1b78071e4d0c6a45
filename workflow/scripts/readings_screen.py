"""Thin adapter: one screening job of the readings search (a screening's cells at one dt): their Pe
sweeps' shards (made by the simulate rules) -> every distinct analysis' calibration numbers, JSON rows."""
from replicate import readings, simio

cfg, group, shards = snakemake.params.cfg, snakemake.params.group, snakemake.params.shards
with open(snakemake.log[0], "w") as log:
    loaded = {e: [simio.load_npz(p) for p in paths] for e, paths in shards.items()}
    rows = readings.screen(cfg, group, loaded, log=lambda m: print(m, file=log, flush=True))
simio.save_json(snakemake.output[0], rows)
