"""Thin adapter: every screened and refined reading -> tables, figure, summary (written by code,
replicate.readings.summary) and the best reading by calibration as a scenario overlay."""
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

from replicate import paper, plotting, provenance, readings, simio  # noqa: E402
from replicate.readings import summary  # noqa: E402

plt.style.use(os.path.join(os.path.dirname(__file__), "matplotlibrc"))
cfg = snakemake.params.cfg
rc = cfg["readings"]
calib, valid = readings.claims(rc)
screened = [r for p in snakemake.input.screens for r in json.load(open(p))]
refined = summary.with_calibration([r for p in snakemake.input.refined for r in json.load(open(p))])

simio.save_text(snakemake.output.csv, summary.screening_csv(cfg, screened, calib))
simio.save_text(snakemake.output.refined, summary.refined_csv(refined, valid))
text, best = summary.markdown(cfg, screened, refined)
simio.save_text(snakemake.output.summary, text)

# figure: (a) the two calibration numbers of every reading of screening 1; (b) screening 1 against 2;
# (c) the refined readings' calibration against validation
thr = rc["calibrated_score"]
main = f"{rc['runs']['Pe_main']:g}"
fig, axs = plt.subplots(1, 3, figsize=(16, 5))
ax = axs[0]
first = [r for r in screened if r["screening"] == 0]
colours = {name: c for (_, name), c in zip(summary.STEP_CLASSES, ("tab:blue", "tab:orange", "tab:red"))}
for name, col in colours.items():
    pts = [
        (r["pe37"]["value"], r["tau_of_pe"][main]["value"])
        for r in first
        if summary.step_class(cfg, r["cell"]["dt_s"]) == name
        and r["pe37"]
        and r["pe37"]["value"] is not None
        and r["tau_of_pe"][main]
    ]
    if pts:
        x, y = np.array(pts).T
        ax.scatter(x, y, s=4, c=col, alpha=0.5, label=f"{name} ({len(pts)})")
tau, pm = paper.value("E_tau_mean"), paper.spread("E_tau_mean")
ax.axhspan(tau - pm, tau + pm, **plotting.BAND, label=f"paper (experiment) {tau:g} $\\pm$ {pm:g} s")
ax.axvline(
    paper.value("S_pe_at_37s"),
    color="k",
    ls=":",
    lw=1,
    label=f"paper: Pe $\\approx$ {paper.value('S_pe_at_37s'):g} at 37 s",
)
ax.set(
    xscale="log",
    yscale="log",
    xlabel="Pe at which $\\langle\\tau\\rangle$ reaches 37 s",
    ylabel=f"$\\langle\\tau\\rangle$ at Pe = {main} (s)",
    title="screening 1: every reading (with a crossing)",
)
ax.legend(fontsize=7, loc="upper right", framealpha=0.9)  # the upper right is empty: <tau> falls with Pe
ax = axs[1]
by = {}
for r in screened:
    by.setdefault(readings.reading_key(r), {})[r["screening"]] = r["calibration"]
pairs = np.array([(v[0], v[1]) for v in by.values() if 0 in v and 1 in v and np.isfinite(v[0]) and np.isfinite(v[1])])
if len(pairs):
    ax.scatter(np.maximum(pairs[:, 0], 1e-3), np.maximum(pairs[:, 1], 1e-3), s=3, c="0.3", alpha=0.4)
ax.axvline(thr, color="tab:red", lw=1, label=f"calibrated: sum of z$^2$ $\\leq$ {thr:g}")
ax.axhline(thr, color="tab:red", lw=1)
ax.set(xscale="log", yscale="log", xlabel="calibration sum of z$^2$, screening 1 (below 10$^{-3}$: at 10$^{-3}$)",
       ylabel="calibration sum of z$^2$, screening 2",
       title="stability: the same readings, fresh streams")
ax.legend(fontsize=7, loc="upper left")
ax = axs[2]
if refined:
    ax.scatter(
        [max(r["calibration_score"], 1e-3) for r in refined],
        [r["validation"] for r in refined],
        s=6,
        c="0.4",
        label=f"refined ({len(refined)})",
    )
    front = summary.pareto(refined)
    ax.plot(
        [max(r["calibration_score"], 1e-3) for r in front],
        [r["validation"] for r in front],
        "o-",
        c="tab:red",
        ms=3,
        label="Pareto front",
    )
    ax.legend(fontsize=7)
else:
    ax.text(0.5, 0.5, "no calibrated reading: nothing refined", ha="center", transform=ax.transAxes)
ax.set(
    xscale="log",
    yscale="log",
    xlabel="calibration sum of z$^2$ (screening; below 10$^{-3}$: at 10$^{-3}$)",
    ylabel="validation sum of z$^2$ (refined runs)",
    title="held-out claims of the calibrated readings",
)
fig.suptitle("Readings of the paper: every combination of its open choices (lower is closer to the paper)")
meta = {
    "target": "readings",
    "git_commit": provenance.git_commit(),
    "config_hash": provenance.digest(cfg),
    "seed": cfg["seed"],
}
plotting.save(fig, snakemake.output.png, snakemake.output.pdf, "readings", meta)

head = [
    "# The readings search's best reading by calibration (pre-registered: lowest calibration sum of z^2 in screening "
    "1);",
    "# results/readings/summary.md says how stable it is and which groups calibrate.  Written by snakemake --cores 2 "
    "readings.",
]
simio.save_text(
    snakemake.output.best,
    "\n".join(head) + "\n" + yaml.safe_dump(readings.as_protocol(cfg, best) if best else {}, sort_keys=True),
)
with open(snakemake.log[0], "w") as log:
    print(f"{len(screened)} screened, {len(refined)} refined", file=log)
