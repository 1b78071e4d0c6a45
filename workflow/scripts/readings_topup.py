"""Thin adapter: every first-stage screening row -> the top-up runs of the cells with a reading above
screening.max_rel_se (a checkpoint: the second stage's jobs are planned from this file)."""
from replicate import readings, simio
from replicate.readings import rows

screened = rows.load_rows(snakemake.input.screens, rows.Screened)
plan = readings.topup_plan(snakemake.params.cfg, screened)
simio.save_json(snakemake.output[0], plan)
with open(snakemake.log[0], "w") as log:
    over = sum(r.rel_se_main > snakemake.params.cfg["readings"]["screening"]["max_rel_se"] for r in screened)
    print(f"{over} of {len(screened)} readings above max_rel_se; {len(plan)} cells topped up", file=log)
    for p in plan:
        print(f"{p['group']} {p['cell_name']}: worst rel se {p['worst_rel_se']:.1%}, {p['lanes']} more rods", file=log)
