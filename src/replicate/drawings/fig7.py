"""How the fig7 target is drawn: its plot data and metrics (replicate.figures.fig7.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData, Tagged


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig7.measure`` hands the drawing: per Pe of the sweep (tagged by its index, in
    order) the drawn trajectory's head, centre and tail (mm); the Pe values and the square's side (mm)."""

    head: Tagged
    centre: Tagged
    tail: Tagged
    Pe: np.ndarray
    side: float



def draw(data, metrics):
    plt = plotting.pyplot()
    pes = data.Pe
    fig, axs = plt.subplots(1, len(pes), figsize=(3.3 * len(pes), 3.5))
    axs = np.atleast_1d(axs)
    for i, (ax, pe) in enumerate(zip(axs, pes)):
        plotting.trajectory(ax, data.head[str(i)], data.centre[str(i)], data.tail[str(i)])
        plotting.chamber_outline(ax, side=data.side)
        f = plotting.value(metrics, f"corner_fraction_Pe{pe:g}")
        n = plotting.value(metrics, f"corners_visited_Pe{pe:g}")
        seen = f"\nhead enters {n:.0f} of 4 corners" if n is not None else ""
        w = metrics["metrics"].get(f"one_stay_share_Pe{pe:g}", {})  # the long runs: a 10-min trajectory in one stay
        if w.get("value") is not None and w.get("ci_high") is not None and w.get("ci_low") is not None:
            seen += f"\nP(10 min in one stay) = {w['value']:.2f} [{w['ci_low']:.2f}, {w['ci_high']:.2f}]"
        ax.set_title(
            f"({'abc'[i] if i < 3 else i}) Pe = {pe:g}; corners {100 * f:.0f} % of time{seen}"
            if f is not None
            else f"Pe = {pe:g}"
        , fontsize=9)
    fig.legend(
        *axs[0].get_legend_handles_labels(), loc="outside lower center", ncol=3, fontsize=7
    )  # below: the trajectories fill the panels
    fig.suptitle(f"Fig. 7 replica: 10 min trajectories in the {data.side:g} mm square")
    return fig

