"""Thin adapter: one simulation point of the readings search (or one refined leader): the analyses of
its runs (made by the workflow's analysis rules) -> scored readings, JSON rows."""
from replicate import readings, simio

cfg = snakemake.params.cfg
pp, files = snakemake.params.point, snakemake.params.files
loaded: dict = {}
with open(snakemake.log[0], "w") as log:
    analysed = []
    for per in files:
        for path in per.values():
            if path not in loaded:
                loaded[path] = simio.load_npz(path)
        analysed.append({e: loaded[path] for e, path in per.items()})
    rows = readings.score_point(cfg, pp, analysed, log=lambda m: print(m, file=log, flush=True))
    if snakemake.rule == "readings_refine":  # a leader of the screening, again with more rods and fresh streams
        lead = snakemake.params.lead
        rows[0]["screened_as"] = lead["reading"]
        rows[0]["screening_score"] = lead["score"]
simio.save_json(snakemake.output[0], rows)
