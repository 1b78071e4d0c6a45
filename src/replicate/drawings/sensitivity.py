"""Figures of the sensitivity study: every number under every one-at-a-time variant, and the
convergence in dt (the study itself is replicate.sensitivity)."""
from __future__ import annotations

import numpy as np

from .. import paper, plotting

SECTION = "sensitivity"
CAPTION = ("Sensitivity study: each of the paper's key numbers under every one-choice-at-a-time variant (95 % error bars; grey band: "
           "the default; dashed red: the paper).")


def _number(pt, tgt, met):
    m = pt["metrics"].get(tgt, {}).get("metrics", {}).get(met)
    if not m or m["value"] is None:
        return np.nan, np.nan
    return m["value"], (m["se"] if m["se"] is not None else np.nan)


def draw(points: dict, numbers) -> object:
    """One panel per number: every variant's value +- 1.96 se, the default as a band, the paper's value."""
    plt = plotting.pyplot()
    names = ["default"] + [k for k in points if k != "default"]
    n = len(numbers)
    cols = 4
    rows = int(np.ceil(n / cols))
    fig, axs = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    x = np.arange(len(names))
    labels = [f"{points[k]['choice'][:22]}: {points[k]['label']}" if k != "default" else "DEFAULT" for k in names]
    for ax, (key, tgt, met, label, claim) in zip(axs.ravel(), numbers):
        ref = paper.value(claim) if claim else None
        vals = np.array([_number(points[k], tgt, met) for k in names])
        v, se = vals[:, 0], vals[:, 1]
        ax.axhspan(v[0] - 1.96 * se[0], v[0] + 1.96 * se[0], color="0.85", lw=0)
        ax.errorbar(x, v, yerr=1.96 * se, fmt="o", ms=3, color="k", ecolor="0.3", lw=0.8)
        if ref is not None:
            ax.axhline(ref, **plotting.PAPER_STYLE, label=f"paper {ref:g}")
            ax.legend(loc="best", fontsize=6)
        ax.set_title(label, fontsize=9)
        ax.set_xticks(x, labels, rotation=90, fontsize=5)
    for ax in axs.ravel()[n:]:
        ax.set_visible(False)
    fig.suptitle("Sensitivity: one choice at a time (error bars 95 %, grey band: default)")
    return fig


def draw_dt(points: dict, numbers, dt_default: float) -> object:
    """Every number against the time step dt (convergence in dt)."""
    plt = plotting.pyplot()
    dts = {dt_default: "default"}
    for k, v in points.items():
        if k.startswith("dt") and v["choice"].startswith("time step"):
            dts[float(v["label"])] = k
    order = sorted(dts)
    n = len(numbers)
    cols = 4
    rows = int(np.ceil(n / cols))
    fig, axs = plt.subplots(rows, cols, figsize=(4 * cols, 3 * rows), squeeze=False)
    for ax, (key, tgt, met, label, claim) in zip(axs.ravel(), numbers):
        ref = paper.value(claim) if claim else None
        vals = np.array([_number(points[dts[d]], tgt, met) for d in order])
        ax.errorbar(order, vals[:, 0], yerr=1.96 * vals[:, 1], fmt="o-", ms=3, color="k")
        ax.axvline(dt_default, color="tab:blue", ls=":", lw=1)
        if ref is not None:
            ax.axhline(ref, **plotting.PAPER_STYLE)
        ax.set(xscale="log", xlabel="time step dt (s)", title=label)
    for ax in axs.ravel()[n:]:
        ax.set_visible(False)
    fig.suptitle("Convergence in dt (dotted: default dt; dashed red: paper)")
    return fig
