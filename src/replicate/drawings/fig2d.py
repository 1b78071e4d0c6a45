"""How the fig2d target is drawn: its plot data and metrics (replicate.figures.fig2d.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig2d.measure`` hands the drawing: per l_r/l (rows) the head's probability in
    the centre, boundary and corner regions (columns) with its 95 % CI."""

    ratios: np.ndarray
    P: np.ndarray
    lo: np.ndarray
    hi: np.ndarray


def draw(data, metrics):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(5, 3.4))
    names = ("centre", "boundary", "corner")
    w = 0.25
    for i, r in enumerate(data.ratios):
        P, lo, hi = data.P[i], data.lo[i], data.hi[i]
        x = np.arange(3) + (i - 1) * w
        if np.all(np.isnan(P)):
            ax.text(x[1], 0.05, "rod does\nnot fit", ha="center", fontsize=7, rotation=90)
            continue
        ax.bar(x, P, width=w, yerr=[P - lo, hi - P], capsize=2, label=f"$l_r/l$ = {r:g}")
    ax.set_xticks(range(3), names)
    # room above the bars (the corner's reach ~0.93) for the paper's statement, which must not cover them
    ax.set(
        ylabel="area-normalised probability of the head",
        title=f"Fig. 2(d), model analogue ({plotting.run_pe(metrics)})",
        ylim=(0, 1.22),
    )
    ax.set_yticks(np.arange(0, 1.01, 0.2))
    ax.text(
        2, 1.2, "paper (experiment):\nhead localised at corners", ha="center", va="top", fontsize=7, color="tab:red"
    )
    ax.legend(loc="upper left")
    return fig

