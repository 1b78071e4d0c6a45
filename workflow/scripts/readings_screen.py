"""Thin adapter: one screening job of the readings search (a screening's cells at one dt): their Pe
sweeps' shards (made by the simulate rules) -> every distinct analysis' calibration numbers (JSON
rows), and the stays of the readings above screening.max_rel_se, which the top-up evaluates again."""
from replicate import readings, simio
from replicate.readings import rows

cfg, group, shards = snakemake.params.cfg, snakemake.params.group, snakemake.params.shards
with open(snakemake.log[0], "w") as log:
    loaded = {e: [simio.load_npz(p) for p in paths] for e, paths in shards.items()}
    screened, kept = readings.screen(cfg, group, loaded, log=lambda m: print(m, file=log, flush=True))
simio.save_npz(snakemake.output.stays, **kept)
simio.save_json(snakemake.output.rows, rows.dump_rows(screened))
