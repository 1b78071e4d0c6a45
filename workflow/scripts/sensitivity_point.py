"""Thin adapter: variants of the sensitivity study -> results/sensitivity/points/{variant}.json.

Each variant's numbers from the analyses of its runs under its analysis choices (made by the
workflow's analysis rules, shared with every other user of the same analysis); the runs' analyses
are read once per job.
"""
import time

from replicate import analysis, provenance, sensitivity, simio

points = snakemake.params.points
out = dict(zip(points, snakemake.output))
t0 = time.perf_counter()
loaded: dict = {}
with open(snakemake.log[0], "w") as log:
    for name, p in points.items():
        for e, path in p["analyses"].items():
            if path not in loaded:  # refused unless made from this run under this variant's analysis
                loaded[path] = analysis.Analysis.load(path, p["specs"][e], p["variant"]["analysis"])
        t1 = time.perf_counter()
        pt = sensitivity.point(
            p["name"], p["variant"], p["roles"], p["specs"], {e: loaded[path] for e, path in p["analyses"].items()}
        )
        pt["config_hash"] = provenance.digest(p)
        simio.save_json(out[name], pt)
        print(
            f"{name}: {len(p['specs'])} runs' analyses fitted in {time.perf_counter() - t1:.1f} s", file=log, flush=True
        )
    print(f"{len(points)} variants in {time.perf_counter() - t0:.1f} s", file=log)
