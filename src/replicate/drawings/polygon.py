"""How the polygon target is drawn: its plot data and metrics (replicate.figures.polygon.measure) -> a matplotlib
figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.polygon.measure`` hands the drawing: the drawn trajectory's head, centre and
    tail (mm), the Pe values and the chamber's vertices (mm)."""

    head: np.ndarray
    centre: np.ndarray
    tail: np.ndarray
    Pe: np.ndarray
    vertices: np.ndarray



def draw(data, metrics):
    plt = plotting.pyplot()
    fig, axs = plt.subplots(1, 4, figsize=(14, 3.6))
    ax = axs[0]
    v = np.vstack([data.vertices, data.vertices[:1]])
    step = max(1, len(data.head) // 60)
    for h, t in zip(data.head[::step], data.tail[::step]):  # the body every few seconds
        ax.plot([t[0], h[0]], [t[1], h[1]], color="0.75", lw=0.6, zorder=1)
    ax.plot(data.head[:, 0], data.head[:, 1], color="tab:blue", lw=0.6, label="head", zorder=2)
    ax.plot(v[:, 0], v[:, 1], "k-", lw=1.5, zorder=3)
    ax.set_aspect("equal")
    ax.set(xlabel="$x$ (mm)", ylabel="$y$ (mm)", title="(a) 10 min, Pe = 13, body rule\n(grey: the rod every few s)")
    pes = data.Pe
    styles = {"body_rule": ("tab:blue", "o", "body rule (redraw)"), "ends_only": ("tab:orange", "s", "ends only")}
    for ax, (name, label, title) in zip(
        axs[1:],
        [
            ("corner_fraction", "time share in concave corners", "(b) corners"),
            ("mean_tau", r"$\langle\tau\rangle$ at concave corners (s)", r"(c) $\langle\tau\rangle$"),
            ("follow_round", "passages followed round", "(d) round the convex corner"),
        ],
    ):
        for k, (role, (c, mk, lab)) in enumerate(styles.items()):
            val, lo, hi = [], [], []
            for pe in pes:
                e = metrics["metrics"].get(f"{name}_{role}_Pe{pe:g}", {})
                val.append(np.nan if e.get("value") is None else e["value"])
                lo.append(np.nan if e.get("ci_low") is None else e["ci_low"])
                hi.append(np.nan if e.get("ci_high") is None else e["ci_high"])
            val, lo, hi = map(np.array, (val, lo, hi))
            x = pes * (1.06 if k else 1 / 1.06)  # side by side
            ax.errorbar(x, val, yerr=[val - lo, hi - val], color=c, marker=mk, ls="-", lw=1, capsize=2, label=lab)
        ax.set_xscale("log")
        ax.set(xlabel="Pe", ylabel=label, title=title)
    axs[1].set_ylim(bottom=0)
    axs[3].set_ylim(0, 1)
    fig.legend(*axs[1].get_legend_handles_labels(), loc="outside lower center", ncol=3, fontsize=8)
    axs[0].legend(loc="upper right", fontsize=7)
    # the chamber's longest side, from its vertices (not typed: a changed chamber retitles the figure)
    edges = np.diff(np.vstack([data.vertices, data.vertices[:1]]), axis=0)
    longest = float(np.hypot(edges[:, 0], edges[:, 1]).max())
    fig.suptitle(f"Polygon chamber (L-shape, long sides {longest:.3g} mm): boundary following, corner trapping and "
                 "the body rule")
    return fig

