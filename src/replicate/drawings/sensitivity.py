"""Figures of the sensitivity study: every number under every one-at-a-time variant, and the
convergence in dt (the study itself is replicate.sensitivity)."""
from __future__ import annotations

import numpy as np

from .. import paper, plotting


def _number(pt, tgt, met):
    m = pt["metrics"].get(tgt, {}).get("metrics", {}).get(met)
    if not m or m["value"] is None:
        return np.nan, np.nan
    return m["value"], (m["se"] if m["se"] is not None else np.nan)


def draw(points: dict, numbers) -> object:
    """One panel per number, as a forest plot: every variant's value +- 1.96 se on its own row (the
    variants named once, on the left of each row of panels), the default as a grey band and the
    paper's value as a dashed line named in the panel's title (no legend over the data)."""
    plt = plotting.pyplot()
    names = ["default"] + [k for k in points if k != "default"]
    n = len(numbers)
    cols = 4
    rows = int(np.ceil(n / cols))
    fig, axs = plt.subplots(
        rows, cols, figsize=(3.3 * cols + 2.6, 0.12 * len(names) * rows + 1.2), squeeze=False, sharey=True
    )
    y = np.arange(len(names))[::-1]  # the default on top
    labels = [f"{points[k]['choice'][:30]}: {points[k]['label']}" if k != "default" else "DEFAULT" for k in names]
    for ax, (key, tgt, met, label, claim) in zip(axs.ravel(), numbers):
        ref = paper.value(claim) if claim else None
        vals = np.array([_number(points[k], tgt, met) for k in names])
        v, se = vals[:, 0], vals[:, 1]
        ax.axvspan(v[0] - 1.96 * se[0], v[0] + 1.96 * se[0], color="0.85", lw=0)
        ax.errorbar(v, y, xerr=1.96 * se, fmt="o", ms=2.5, color="k", ecolor="0.3", lw=0.8)
        if ref is not None:
            ax.axvline(ref, **plotting.PAPER_STYLE)
        ax.set_title(label + (f"\n(red dashed: paper {ref:g})" if ref is not None else ""), fontsize=8)
        ax.tick_params(axis="x", labelsize=7)
        ax.grid(axis="y", color="0.93", lw=0.5)
    for ax in axs[:, 0]:
        ax.set_yticks(y, labels, fontsize=6)
    for ax in axs.ravel()[n:]:
        ax.set_visible(False)
    fig.suptitle("Sensitivity: one choice at a time (error bars 95 %, grey band: the default's 95 %)")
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
