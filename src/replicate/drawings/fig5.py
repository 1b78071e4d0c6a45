"""How the fig5 target is drawn: its plot data and metrics (replicate.figures.fig5.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import paper, plotting
from ..plotdata import PlotData, Tagged


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig5.measure`` hands the drawing: <tau> per Pe with its CI and n; where the
    split fits ran, tau_a, tau_b and their ratio per Pe as (value, low, high) by name; the square's side (mm)."""

    Pe: np.ndarray
    mean: np.ndarray
    ci_low: np.ndarray
    ci_high: np.ndarray
    n: np.ndarray
    split: Tagged = field(default_factory=dict)
    side: float | None = None



def draw(data, metrics):
    plt = plotting.pyplot()
    split = "tau_a" in data.split
    fig, axes = plt.subplots(3 if split else 1, 1, figsize=(7.4, 9.6 if split else 3.6), squeeze=False, sharex=True)
    ax = axes[0, 0]
    tau, pm, pe = paper.value("E_tau_mean"), paper.spread("E_tau_mean"), paper.value("S_pe_at_37s")
    ax.axhspan(tau - pm, tau + pm, **plotting.BAND, label=f"paper (experiment) {tau:g} $\\pm$ {pm:g} s")
    ax.axhline(tau, **plotting.PAPER_STYLE)
    ax.axvline(pe, color="tab:red", ls=":", lw=1, label=f"paper: match at Pe $\\approx$ {pe:g}")
    ax.errorbar(data.Pe, data.mean, yerr=[data.mean - data.ci_low, data.ci_high - data.mean],
                fmt="o-", color="k", ms=4,
                label=r"SPR $\langle\tau\rangle$ (95 % CI)")
    pe37 = plotting.value(metrics, "Pe_at_tau37")
    if pe37 is not None:
        mm = metrics["metrics"]["Pe_at_tau37"]
        hi = mm["ci_high"] if mm["ci_high"] is not None else float("inf")
        ci = f" [{mm['ci_low']:.3g}, {hi:.3g}]" if mm["ci_low"] is not None else " (no interval: fewer than 16 units)"
        ax.axvline(pe37, color="tab:blue", lw=1, label=f"replica: 37 s at Pe = {pe37:.3g}{ci}")
    ax.set(xscale="log", yscale="log", ylabel=r"mean trapping time $\langle\tau\rangle$ (s)",
           title=f"Fig. 5 replica: {data.side:g} mm square" if data.side is not None else "Fig. 5 replica: square")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))  # beside the axes: the band spans them
    if split:
        _split_panels(axes[1, 0], axes[2, 0], data)
    axes[-1, 0].set_xlabel("Péclet number Pe")
    for a in axes[:, 0]:
        _ticks(a)
    if split:
        axes[0, 0].set_title("(a) " + axes[0, 0].get_title())
    return fig


def _split_panels(ax, axr, d):
    """(b) tau_a and tau_b of the split exponential fits against Pe, (c) their ratio, with the paper's
    simulated values at Pe 13 (Fig. 9(d)): does any Pe give the paper's P(tau)?"""
    ta, tb = paper.value("S_tau_a_dl0"), paper.value("S_tau_b_dl0")
    pe = paper.value("S_pe_at_37s")
    for key, colour, name, ref in (("tau_a", "tab:green", r"$\tau_a$ ($\tau$ < 35 s)", ta),
                                   ("tau_b", "tab:purple", r"$\tau_b$ ($\tau \geq$ 35 s)", tb)):
        y, lo, hi = d.split[key].T
        ax.errorbar(d.Pe, y, yerr=[y - lo, hi - y], fmt="o-", color=colour, ms=4,
                    label=f"SPR {name} (95 % CI)")
        ax.axhline(ref, color=colour, ls="--", lw=1, label=f"paper SPR {name} = {ref:g} s (Pe {pe:g})")
    ax.plot([pe], [ta], "s", mfc="none", color="tab:red", ms=8, label="paper's (Pe, value), Fig. 9(d)")
    ax.plot([pe], [tb], "s", mfc="none", color="tab:red", ms=8)
    ax.set(xscale="log", yscale="log", ylabel="decay time (s)",
           title="(b) split exponential fits of P($\\tau$) at each Pe")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
    r, lo, hi = d.split["ratio"].T
    axr.errorbar(d.Pe, r, yerr=[r - lo, hi - r], fmt="o-", color="k", ms=4,
                 label=r"SPR $\tau_b/\tau_a$ (95 % CI, delta method)")
    axr.axhline(tb / ta, color="tab:red", ls="--", lw=1, label=f"paper SPR {tb:g}/{ta:g} = {tb / ta:.2g} (Pe {pe:g})")
    axr.set(xscale="log", yscale="log", ylabel=r"$\tau_b / \tau_a$",
            title=r"(c) the shape of P($\tau$): $\tau_b/\tau_a$")
    axr.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))


def _ticks(ax):
    """Labelled ticks at 1-2-5 steps on both log axes (the default labels only the decades: none below 10)."""
    from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

    for axis in (ax.xaxis, ax.yaxis):
        lo, hi = (ax.get_xlim() if axis is ax.xaxis else ax.get_ylim())
        ticks = [k * 10.0**e for e in range(-3, 5) for k in (1, 2, 5) if lo <= k * 10.0**e <= hi]
        axis.set_major_locator(FixedLocator(ticks))
        axis.set_major_formatter(ScalarFormatter())
        axis.set_minor_formatter(NullFormatter())

