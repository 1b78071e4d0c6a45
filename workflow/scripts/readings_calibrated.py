"""Thin adapter: every screened reading -> the calibrated ones by cell, with their refined runs (a
checkpoint: the refinement's jobs are planned from this file)."""
from replicate import readings, simio
from replicate.readings import rows

screened = rows.load_rows(snakemake.input.screens, rows.Screened)
plan = readings.refinement_plan(snakemake.params.cfg, screened)
simio.save_json(snakemake.output[0], plan)
with open(snakemake.log[0], "w") as log:
    for p in plan:
        print(f"{p['cell_name']}: {len(p['readings'])} calibrated readings, {p['lanes']} rods per run", file=log)
