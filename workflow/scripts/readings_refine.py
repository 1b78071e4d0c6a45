"""Thin adapter: one refined cell of the readings search: its runs' shards (made by the simulate rules;
in the second round, both rounds' rods of each run together) -> the held-out claims of every
calibrated reading of the cell, every fit method and D_l variant."""
from replicate import readings, simio
from replicate.readings import rows

cfg, cell, shards = snakemake.params.cfg, snakemake.params.cell, snakemake.params.shards
with open(snakemake.log[0], "w") as log:
    loaded = {e: [simio.load_npz(p) for p in paths] for e, paths in shards.items()}
    refined = readings.refine(cfg, cell, loaded, log=lambda m: print(m, file=log, flush=True))
simio.save_json(snakemake.output[0], rows.dump_rows(refined))
