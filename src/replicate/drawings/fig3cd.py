"""How the fig3cd target is drawn: its plot data and metrics (replicate.figures.fig3cd.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import paper, plotting
from ..plotdata import PlotData, Tagged, TaggedFloat


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig3cd.measure`` hands the drawing: a sample of (x, v) per speed (``vh``, ``vc``),
    the binned means and se, the fits' amplitudes (mm/s) and the rod's v_r (mm/s)."""

    x: np.ndarray
    samples: Tagged
    bin_centre: np.ndarray
    mean: Tagged
    se: Tagged
    fit: TaggedFloat
    v_r: float



def draw(data, metrics):
    plt = plotting.pyplot()
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.4))
    x = np.linspace(-1, 1, 200)
    v_h = paper.value("E_vh")
    for ax, key, lab, curve, fit in (
        (axs[0], "vh", r"$v_h^\parallel$ (mm s$^{-1}$)", lambda v: v * x, data.fit["vh"]),
        (axs[1], "vc", r"$v_c^\parallel$ (mm s$^{-1}$)", lambda v: v * x**3, data.fit["vc"]),
    ):
        ax.scatter(data.x, data.samples[key], s=1, c="0.6", alpha=0.2, rasterized=True)
        ax.errorbar(
            data.bin_centre,
            data.mean[key],
            yerr=data.se[key],
            fmt="o",
            ms=3,
            color="k",
            label="SPR, binned mean $\\pm$ se",
        )
        ax.plot(x, curve(fit), color="tab:blue", label=f"fit: {fit:.3f} mm/s")
        ax.plot(x, curve(data.v_r), **plotting.PAPER_STYLE,
                label=(f"paper Eq. (1), $v_h$={v_h:g}" if key == "vh" else "paper Eq. (6), $v_r\\sin^3\\psi_b$"))
        ax.set(xlabel=r"$\sin\psi_b$", ylabel=lab, ylim=(-3, 3))
        ax.legend(loc="upper left")
    axs[0].set_title("Fig. 3(c), model analogue")
    axs[1].set_title("Fig. 3(d), model analogue")
    return fig

