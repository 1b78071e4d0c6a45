"""How the fig6b target is drawn: its plot data and metrics (replicate.figures.fig6b.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig6b.measure`` hands the drawing: the drawn trajectory's head, centre and tail
    (mm) and the circle's radius (mm)."""

    head: np.ndarray
    centre: np.ndarray
    tail: np.ndarray
    R: float



def draw(data, metrics):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(4, 4))
    plotting.trajectory(ax, data.head, data.centre, data.tail)
    plotting.chamber_outline(ax, R=float(data.R))
    f = plotting.value(metrics, "contact_fraction")
    ax.set_title(
        f"Fig. 6(b) replica: 10 min, Pe = 9.5\nhead in contact {100 * f:.0f} % of the time"
        if f is not None
        else "Fig. 6(b)"
    )
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7)  # beside the chamber: the trajectory fills it
    return fig

