"""Thin adapter: one screening job's first-stage rows, the stays it kept and its cells' top-up runs
(made by simulate_rod) -> its final rows (readings above max_rel_se evaluated again)."""
from replicate import readings, simio
from replicate.readings import rows

cfg, group, topups, shards = (
    snakemake.params.cfg,
    snakemake.params.group,
    snakemake.params.topups,
    snakemake.params.shards,
)
first = rows.load_rows([snakemake.input.rows], rows.Screened)
kept = simio.load_npz(snakemake.input.stays)
with open(snakemake.log[0], "w") as log:
    loaded = {e: [simio.load_npz(p) for p in paths] for e, paths in shards.items()}
    final = readings.rescreen(cfg, group, first, kept, topups, loaded, log=lambda m: print(m, file=log, flush=True))
simio.save_json(snakemake.output[0], rows.dump_rows(final))
