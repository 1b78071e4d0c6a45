"""How the fig4d target is drawn: its plot data and metrics (replicate.figures.fig4d.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import paper, plotting
from ..plotdata import PlotData


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig4d.measure`` hands the drawing: Eq. (7)'s curves and the noise-free rod's
    psi_b(t) per start fraction of psi_o, and psi_o (rad)."""

    t: np.ndarray
    curves: np.ndarray
    sims: np.ndarray
    fracs: np.ndarray
    psi_o: float



def draw(data, metrics):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(4.5, 3.4))
    for frac, c, s in zip(data.fracs, data.curves, data.sims):
        ax.plot(data.t, c, label=rf"Eq. (7), $\psi_b(0)={frac:g}\,\psi_o$")
        ax.plot(data.t, s, "k:", lw=1)
    ax.plot([], [], "k:", label="noise-free SPR kernel")
    ax.axhline(
        float(data.psi_o),
        **plotting.PAPER_STYLE,
        label=rf"$\psi_o=\cos^{{-1}}(l_r/2R)$ = {float(data.psi_o):.3f} (paper $\simeq${paper.value('K_psi_o'):g})",
    )
    ax.set(xlabel="time $t$ (s)", ylabel=r"$\psi_b$ (rad)", title="Fig. 4(d) replica: R = 20 mm, $l_r$ = 15 mm")
    ax.legend(loc="lower right")
    return fig

