"""How the fig5 target is drawn: its plot data and metrics (replicate.figures.fig5.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from .. import paper, plotting


def draw(d, m):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(7.4, 3.6))
    tau, pm, pe = paper.value("E_tau_mean"), paper.spread("E_tau_mean"), paper.value("S_pe_at_37s")
    ax.axhspan(tau - pm, tau + pm, **plotting.BAND, label=f"paper (experiment) {tau:g} $\\pm$ {pm:g} s")
    ax.axhline(tau, **plotting.PAPER_STYLE)
    ax.axvline(pe, color="tab:red", ls=":", lw=1, label=f"paper: match at Pe $\\approx$ {pe:g}")
    ax.errorbar(d["Pe"], d["mean"], yerr=[d["mean"] - d["ci_low"], d["ci_high"] - d["mean"]], fmt="o-", color="k", ms=4,
                label=r"SPR $\langle\tau\rangle$ (95 % CI)")
    pe37 = plotting.value(m, "Pe_at_tau37")
    if pe37 is not None:
        mm = m["metrics"]["Pe_at_tau37"]
        hi = mm["ci_high"] if mm["ci_high"] is not None else float("inf")
        ax.axvline(
            pe37, color="tab:blue", lw=1, label=f"replica: 37 s at Pe = {pe37:.3g} [{mm['ci_low']:.3g}, {hi:.3g}]"
        )
    ax.set(xscale="log", yscale="log", xlabel="Péclet number Pe", ylabel=r"mean trapping time $\langle\tau\rangle$ (s)",
           title=f"Fig. 5 replica: {float(d['side']):g} mm square" if "side" in d else "Fig. 5 replica: square")
    # labelled ticks at 1-2-5 steps on both log axes (the default labels only the decades: none below 10)
    from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

    for axis in (ax.xaxis, ax.yaxis):
        lo, hi = (ax.get_xlim() if axis is ax.xaxis else ax.get_ylim())
        ticks = [k * 10.0**e for e in range(-3, 5) for k in (1, 2, 5) if lo <= k * 10.0**e <= hi]
        axis.set_major_locator(FixedLocator(ticks))
        axis.set_major_formatter(ScalarFormatter())
        axis.set_minor_formatter(NullFormatter())
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))  # beside the axes: the band spans them
    return fig

