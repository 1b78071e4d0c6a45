"""Thin adapter: one simulation point of the readings search (or one refined leader) -> JSON rows."""
import json

from replicate import readings, simio

cfg = snakemake.params.cfg
rc = cfg["readings"]
with open(snakemake.log[0], "w") as log:
    say = lambda m: print(m, file=log, flush=True)  # noqa: E731
    if snakemake.rule == "readings_point":
        i = int(snakemake.wildcards.i)
        sim = readings.simulation_design(rc, readings.design_seed(cfg))[i]
        rec = readings.record_interval(sim["dt_s"], rc["runs"]["frames_s"])
        analyses = readings.analysis_design(rc, readings.design_seed(cfg, i), rec)
        rows = readings.evaluate_point(cfg, f"reading{i}", sim, analyses, rc["runs"]["lanes"], log=say)
    else:  # a leader of the screening, again with more rods and fresh streams (new run names)
        k = int(snakemake.wildcards.k)
        screened = [r for p in snakemake.input.points for r in json.load(open(p))]
        lead = readings.leaders(screened, rc["refine"]["keep"])[k]
        rows = readings.evaluate_point(cfg, f"leader{k}", lead["simulation"], [lead["analysis"]], rc["runs"]["lanes"] * rc["refine"]["factor"], log=say)
        rows[0]["screened_as"] = lead["reading"]
        rows[0]["screening_score"] = lead["score"]
simio.save_json(snakemake.output[0], rows)
