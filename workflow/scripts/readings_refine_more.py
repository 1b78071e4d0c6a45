"""Thin adapter: the refinement's plan and its first round's rows -> the second round's runs, for the
cells with an evaluation short of the statistics (a checkpoint: its jobs are planned from this file)."""
import json

from replicate import readings, simio
from replicate.readings import rows

plan = json.load(open(snakemake.input.plan))
refined = [rows.load_rows([p], rows.Refined) for p in snakemake.input.refined]
more = readings.refine_more_plan(snakemake.params.cfg, plan, refined)
simio.save_json(snakemake.output[0], more)
with open(snakemake.log[0], "w") as log:
    for m in more:
        print(
            f"cell{m['c']} {m['cell_name']}: {m['short']} of {m['of']} evaluations short (x{m['factor']:.3g}); "
            f"{m['lanes']} + {m['extra_lanes']} rods",
            file=log,
        )
