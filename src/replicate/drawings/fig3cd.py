"""How the fig3cd target is drawn: its plot data and metrics (replicate.figures.fig3cd.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

import numpy as np

from .. import paper, plotting


def draw(data, metrics):
    plt = plotting.pyplot()
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.4))
    x = np.linspace(-1, 1, 200)
    v_h = paper.value("E_vh")
    for ax, key, lab, curve, fit in (
        (axs[0], "vh", r"$v_h^\parallel$ (mm s$^{-1}$)", lambda v: v * x, float(data["vh_fit"])),
        (axs[1], "vc", r"$v_c^\parallel$ (mm s$^{-1}$)", lambda v: v * x**3, float(data["vc_fit"])),
    ):
        ax.scatter(data["x"], data[key], s=1, c="0.6", alpha=0.2, rasterized=True)
        ax.errorbar(
            data["bin_centre"],
            data[f"{key}_mean"],
            yerr=data[f"{key}_se"],
            fmt="o",
            ms=3,
            color="k",
            label="SPR, binned mean $\\pm$ se",
        )
        ax.plot(x, curve(fit), color="tab:blue", label=f"fit: {fit:.3f} mm/s")
        ax.plot(x, curve(float(data["v_r"])), **plotting.PAPER_STYLE,
                label=(f"paper Eq. (1), $v_h$={v_h:g}" if key == "vh" else "paper Eq. (6), $v_r\\sin^3\\psi_b$"))
        ax.set(xlabel=r"$\sin\psi_b$", ylabel=lab, ylim=(-3, 3))
        ax.legend(loc="upper left")
    axs[0].set_title("Fig. 3(c), model analogue")
    axs[1].set_title("Fig. 3(d), model analogue")
    return fig

