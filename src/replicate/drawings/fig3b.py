"""How the fig3b target is drawn: its plot data and metrics (replicate.figures.fig3b.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig3b.measure`` hands the drawing: the head-in-contact samples (s, psi_b and their
    region), the square's side (mm) and Eq. (5)'s curve."""

    s: np.ndarray
    psi_b: np.ndarray
    region: np.ndarray
    side: float
    s_curve: np.ndarray
    psi_curve: np.ndarray


def draw(data, metrics):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(7, 3.2))
    side = float(data.side)
    ax.scatter(data.s, data.psi_b, s=1, c="0.4", alpha=0.3, rasterized=True, label="SPR, head in contact")
    for k in range(4):
        ax.plot(k * side + data.s_curve, data.psi_curve, color="k", ls="--", lw=1)
        ax.plot((k + 1) * side - data.s_curve, -data.psi_curve, color="k", ls="--", lw=1)
    for k in range(5):
        ax.axvline(k * side, color="tab:red", ls=":", lw=1)
    ax.plot([], [], "k--", label=r"Eq. (5), $\psi_b(0)=0.01$ rad")
    ax.set(
        xlabel="perimeter position $s$ (mm)",
        ylabel=r"$\psi_b$ (rad)",
        xlim=(0, 4 * side),
        # every drawn sample: a head in contact can point away from the wall (|psi_b| > pi/2, beyond the
        # paper's axis, marked)
        ylim=np.array([-1.0, 1.0]) * (max(np.pi / 2, float(np.max(np.abs(data.psi_b), initial=0.0))) + 0.1),
    )
    for y in (-np.pi / 2, np.pi / 2):
        ax.axhline(y, color="tab:cyan", ls=":", lw=1)
    ax.plot([], [], color="tab:cyan", ls=":", label=r"$\psi_b = \pm\pi/2$, the paper's axis ends")
    f = plotting.value(metrics, "fraction_below_kinematic_curve")
    ax.set_title(f"Fig. 3(b), model analogue: {plotting.run_pe(metrics)}, l = {side:g} mm; "
                 f"{100 * f:.1f} % of boundary samples below the curves" if f is not None else "Fig. 3(b)")
    ax.legend(
        loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3, markerscale=6
    )  # below the axes: the points fill them
    return fig

