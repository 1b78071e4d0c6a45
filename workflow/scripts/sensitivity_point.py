"""Thin adapter: variants of the sensitivity study -> results/sensitivity/points/{variant}.json.

One variant with runs of its own (rule sensitivity_point), or every variant that re-analyses
the default runs (rule sensitivity_reanalysis): those runs are then read once and each
analysis shared by the variants that differ only in their fits.
"""
import time

from replicate import provenance, sensitivity, simio

points = snakemake.params.points
out = dict(zip(points, snakemake.output))
t0 = time.perf_counter()
shards: dict = {}
with open(snakemake.log[0], "w") as log:
    for name, p in points.items():
        for e, spec in p["specs"].items():
            if e not in shards:
                shards[e] = [simio.load_npz(path) for path in p["shards"][e]]
        t1 = time.perf_counter()
        pt = sensitivity.point(p["name"], p["variant"], p["roles"], p["specs"], {e: shards[e] for e in p["specs"]})
        pt["config_hash"] = provenance.digest(p)
        simio.save_json(out[name], pt)
        print(f"{name}: {len(p['specs'])} runs analysed in {time.perf_counter() - t1:.1f} s", file=log, flush=True)
    print(f"{len(points)} variants in {time.perf_counter() - t0:.1f} s", file=log)
