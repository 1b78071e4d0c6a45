"""Thin adapter: every screened reading -> the refine.keep leaders by calibration score (a checkpoint:
their refinement runs are planned from this file)."""
import json

from replicate import readings, simio

screened = [r for p in snakemake.input.points for r in json.load(open(p))]
lead = readings.leaders(screened, snakemake.params.keep)
simio.save_json(snakemake.output[0], [{"reading": r["reading"], "simulation": r["simulation"], "analysis": r["analysis"], "score": r["score"]} for r in lead])
with open(snakemake.log[0], "w") as log:
    print(", ".join(r["reading"] for r in lead), file=log)
