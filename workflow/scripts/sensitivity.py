"""Thin adapter: every sensitivity point -> metrics, ranking table and figures."""
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from replicate import figures, plotting, provenance, sensitivity, simio  # noqa: E402

plt.style.use(os.path.join(os.path.dirname(__file__), "matplotlibrc"))
points = {}
for path in snakemake.input.points:
    with open(path) as fh:
        pt = json.load(fh)
    points[pt["variant"]] = pt
summary = sensitivity.summarise(points)
conv = sensitivity.dt_convergence(points, snakemake.params.dt_default, snakemake.params.finest)
provenance_of = {
    "target": "sensitivity",
    "git_commit": provenance.git_commit(),
    "config_hash": provenance.digest([points[k].get("config_hash") for k in sorted(points)]),
    "seeds": [
        json.loads(s)
        for s in sorted({json.dumps(s, sort_keys=True) for v in points.values() for s in v.get("seeds", [])})
    ],
}
if snakemake.rule == "sensitivity_dt":  # the dt figure, in a job of its own beside the summary
    fig = figures.STUDIES["sensitivity_dt"].drawer()(points, sensitivity.NUMBERS, snakemake.params.dt_default)
    plotting.save(fig, snakemake.output.png, snakemake.output.pdf, "sensitivity_dt", provenance_of)
else:
    finest = points.get(snakemake.params.finest, {}).get("label", "?")
    simio.save_text(snakemake.output.table, sensitivity.ranking_markdown(summary, conv, finest))
    metrics = dict(
        provenance_of,
        rows=summary["rows"],
        ranking=summary["ranking"],
        dt_convergence=conv,
        points={
            k: {
                "choice": v["choice"],
                "label": v["label"],
                "numbers": {n[0]: sensitivity.point_metric(v, n[1], n[2]) for n in sensitivity.NUMBERS},
            }
            for k, v in points.items()
        },
        metrics={
            f"{n[0]}[{k}]": dict(m, description=f"{n[3]} under {v['choice']} = {v['label']}")
            for k, v in points.items()
            for n in sensitivity.NUMBERS
            if (m := sensitivity.point_metric(v, n[1], n[2]))
        },
    )
    simio.save_json(snakemake.output.metrics, metrics)
    fig = figures.STUDIES["sensitivity"].drawer()(points, sensitivity.NUMBERS)
    plotting.save(fig, snakemake.output.png, snakemake.output.pdf, "sensitivity", metrics)
with open(snakemake.log[0], "w") as log:
    print(f"{snakemake.rule}: {len(points)} variants", file=log)
