"""The readings search's figure (``snakemake readings``; the search is replicate.readings): every
screened reading's calibration, its stability across the two screenings and the refined readings'
held-out claims."""

from __future__ import annotations

import numpy as np

from .. import paper, plotting, readings
from ..readings import summary


def draw(cfg: dict, screened: list, refined: list) -> object:
    """(a) the two calibration numbers of every reading of screening 1, by time-step class; (b)
    screening 1 against 2; (c) the refined readings' calibration against validation."""
    plt = plotting.pyplot()
    rc = cfg["readings"]
    thr = rc["calibrated_score"]
    main = f"{rc['runs']['Pe_main']:g}"
    fig, axs = plt.subplots(1, 3, figsize=(16, 5))
    ax = axs[0]
    first = [r for r in screened if r.screening == 0]
    colours = {name: c for (_, name), c in zip(summary.STEP_CLASSES, ("tab:blue", "tab:orange", "tab:red"))}
    for name, col in colours.items():
        pts = [
            (r.pe37["value"], r.tau_of_pe[main]["value"])
            for r in first
            if summary.step_class(cfg, r.cell["dt_s"]) == name
            and r.pe37
            and r.pe37["value"] is not None
            and r.tau_of_pe[main]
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
        by.setdefault(readings.reading_key(r), {})[r.screening] = r.calibration
    pairs = np.array(
        [(v[0], v[1]) for v in by.values() if 0 in v and 1 in v and np.isfinite(v[0]) and np.isfinite(v[1])]
    )
    if len(pairs):
        ax.scatter(np.maximum(pairs[:, 0], 1e-3), np.maximum(pairs[:, 1], 1e-3), s=3, c="0.3", alpha=0.4)
    ax.axvline(thr, color="tab:red", lw=1, label=f"calibrated: sum of z$^2$ $\\leq$ {thr:g}")
    ax.axhline(thr, color="tab:red", lw=1)
    ax.set(
        xscale="log",
        yscale="log",
        xlabel="calibration sum of z$^2$, screening 1 (below 10$^{-3}$: at 10$^{-3}$)",
        ylabel="calibration sum of z$^2$, screening 2",
        title="stability: the same readings, fresh streams",
    )
    ax.legend(fontsize=7, loc="upper left")
    ax = axs[2]
    if refined:
        ax.scatter(
            [max(r.calibration_score, 1e-3) for r in refined],
            [r.validation for r in refined],
            s=6,
            c="0.4",
            label=f"refined ({len(refined)})",
        )
        front = summary.pareto(refined)
        ax.plot(
            [max(r.calibration_score, 1e-3) for r in front],
            [r.validation for r in front],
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
    return fig
