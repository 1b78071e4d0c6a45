"""How the fig4e target is drawn: its plot data and metrics (replicate.figures.fig4e.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import paper, plotting
from ..plotdata import PlotData


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig4e.measure`` hands the drawing: <|psi_b|> per R/l_r with its CI and sd, and
    Eq. (8)'s curve."""

    ratio: np.ndarray
    mean: np.ndarray
    ci_low: np.ndarray
    ci_high: np.ndarray
    sd: np.ndarray
    curve_ratio: np.ndarray
    curve_psi_o: np.ndarray



def draw(data, metrics):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(4.5, 3.4))
    ax.plot(data.curve_ratio, data.curve_psi_o, "k-", label=r"Eq. (8) $\psi_o$")
    ax.errorbar(
        data.ratio,
        data.mean,
        yerr=[data.mean - data.ci_low, data.ci_high - data.mean],
        fmt="o",
        color="tab:blue",
        label=r"SPR mean $|\psi_b|$ (95 % CI)",
    )
    ax.errorbar(data.ratio, data.mean, yerr=data.sd, fmt="none", ecolor="tab:blue", alpha=0.3, label="SPR sd")
    sim, sim_pm = paper.value("S_circle_mean_psi_b"), paper.spread("S_circle_mean_psi_b")
    exp, exp_pm = paper.value("E_circle_psi_b"), paper.spread("E_circle_psi_b")
    # the paper's circle: R = 20 mm, l_r = 15 mm (R/l_r = 1.33); the experiment drawn beside it
    ax.errorbar(
        [1.33], [sim], yerr=[sim_pm], fmt="s", color="tab:red", mfc="none", label=f"paper SPR {sim:g} $\\pm$ {sim_pm:g}"
    )
    ax.errorbar(
        [1.36],
        [exp],
        yerr=[exp_pm],
        fmt="^",
        color="tab:orange",
        mfc="none",
        label=f"paper (experiment) {exp:g} $\\pm$ {exp_pm:g}",
    )
    ax.set(
        xlabel="$R/l_r$",
        ylabel=r"$\psi_o$, $\langle|\psi_b|\rangle$ (rad)",
        title="Fig. 4(e) replica: Pe = 9.5",
        ylim=(0, np.pi / 2),
    )
    ax.legend(loc="lower right")
    return fig

