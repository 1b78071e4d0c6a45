"""How the fig9 target is drawn: its plot data and metrics (replicate.figures.fig9.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import paper, plotting
from ..plotdata import PlotData, Tagged, TaggedFloat


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig9.measure`` hands the drawing.  By run (``Dl0`` rigid, ``Dl3.6`` fluctuating):
    P(psi_c) on ``bins_psi``, P(tau) on its own bins, the drawn fits (the Gaussian's mean and sd, rad; the split
    exponentials' tau_a and tau_b, s).  The rigid run's stays split at ``split`` (s): P(psi_c) of the short and
    the long stays (``Ppsic_stays``), the short stays' two-normal mixture (``mix``: mu1, sd1, mu2, sd2 in rad,
    w1), the long stays' mean and sd (rad), a sample of (|psi_ci|, tau) for panel (e).  The edge window of
    panel (b)'s note (rad), the square's side (mm) and the run's Pe."""

    Ppsic: Tagged
    bins_psi: np.ndarray
    Ptau: Tagged
    bins_tau: Tagged
    psi_c_mean_fit: TaggedFloat
    psi_c_sd_fit: TaggedFloat
    tau_a_fit: TaggedFloat
    tau_b_fit: TaggedFloat
    Ppsic_stays: Tagged
    mix: TaggedFloat
    long_mean: float
    long_sd: float
    scatter_tau: np.ndarray
    scatter_psi_ci: np.ndarray
    split: float
    edge_half_width: float
    side: float | None = None
    Pe: float | None = None



def _orientation(ax, data, xc, xs):
    """Panel (b): P(psi_c) with and without length fluctuations, our Gaussian fits and the paper's."""
    P = paper.value
    gauss = plotting.gauss
    for tag, c, lab in (("Dl0", "k", "$D_l$=0"), ("Dl3.6", "tab:blue", "$D_l$=3.6")):
        mu, sd = data.psi_c_mean_fit[tag], data.psi_c_sd_fit[tag]
        ax.step(xc, data.Ppsic[tag], where="mid", color=c, label=f"SPR {lab}: {mu:.2f}, sd {sd:.2f}")
        ax.plot(xs, gauss(xs, mu, sd), color=c, ls=":")
    ax.plot([], [], color="0.3", ls=":", label="our Gaussian fits (dotted, colour of their data)")
    ax.plot(xs, gauss(xs, P("S_psic_mean_dl0"), P("S_psic_sd_dl0")), **plotting.PAPER_STYLE,
            label=f"paper SPR $D_l$=0: {P('S_psic_mean_dl0'):g}, sd {P('S_psic_sd_dl0'):g}")
    ax.plot(xs, gauss(xs, P("S_psic_mean_dl36"), P("S_psic_sd_dl36")), color="tab:red", ls="-.", lw=1,
            label=f"paper SPR $D_l$=3.6: {P('S_psic_mean_dl36'):g}, sd {P('S_psic_sd_dl36'):g}")
    ax.set(xlabel=r"$\psi_c$ (rad)", ylabel=r"$P(\psi_c)$ (rad$^{-1}$)", title="(b) orientation at the corner")
    ax.set_ylim(
        0, 1.45 * max(*(np.nanmax(p) for p in data.Ppsic.values()), 1.0)
    )  # room above the curves for the legend
    ax.legend(fontsize=7, loc="upper left")


def _value(metrics, name):
    """A metric's value from the target's metrics file (its ``metrics`` dict); None where missing."""
    m = (metrics or {}).get("metrics", {}).get(name) or {}
    v = m.get("value")
    return float(v) if v is not None and np.isfinite(float(v)) else None


def _shape_note(ax, data, metrics):
    """Panel (b)'s shape beside its moments (issue 49): the mass near the walls' directions against the fitted
    Gaussian's, and the mass outside [0, pi/2], at D_l = 0."""
    edge, gauss_edge = _value(metrics, "psi_c_edge_share_Dl0"), _value(metrics, "psi_c_edge_share_gauss_Dl0")
    out = _value(metrics, "psi_c_outside_share_Dl0")
    if edge is None or gauss_edge is None or out is None:
        return
    w = data.edge_half_width
    # right of the curves (psi_c > 2 rad, where P(psi_c) is nil), below the legend
    ax.text(0.99, 0.62, f"$D_l$=0, mass within\n{w:g} rad of 0 or $\\pi/2$: {edge:.3f}\n"
            f"(its Gaussian: {gauss_edge:.3f});\n"
            f"outside [0, $\\pi/2$]: {out:.3f}", transform=ax.transAxes, fontsize=6.5, ha="right", va="top")


def _alternative_note(ax, metrics, split):
    """Panel (f) read otherwise (issue 49): the short stays' entry angle at pi/4 and the mean of the long stays."""
    entry, long_mean = _value(metrics, "short_entry_density_at_bisector"), _value(metrics, "tau_long_mean")
    if entry is None or long_mean is None:
        return
    ax.text(0.98, 0.97, f"another reading: short stays' entry\nangle at $\\pi/4$ {entry:.2f} x uniform;\n"
            f"mean of stays $\\geq${split:g} s: {long_mean:.3g} s", transform=ax.transAxes, fontsize=6.5, ha="right",
            va="top")


def draw(data, metrics):
    plt = plotting.pyplot()
    P = paper.value
    gauss = plotting.gauss
    fig, axs = plt.subplots(2, 2, figsize=(8.5, 6.5))
    bp = data.bins_psi
    xc = 0.5 * (bp[1:] + bp[:-1])
    xs = np.linspace(bp[0], bp[-1], 300)
    _orientation(axs[0, 0], data, xc, xs)
    _shape_note(axs[0, 0], data, metrics)
    ax = axs[0, 1]
    split = data.split
    for tag, c, lab in (("Dl0", "k", "$D_l$=0"), ("Dl3.6", "tab:blue", "$D_l$=3.6")):
        b = data.bins_tau[tag]
        Pt = data.Ptau[tag]
        ok = Pt > 0
        ta, tb = data.tau_a_fit[tag], data.tau_b_fit[tag]
        ax.semilogy(0.5 * (b[1:] + b[:-1])[ok], Pt[ok], "o", ms=3, color=c,
                    label=f"SPR {lab}: " + r"$\tau_a$=%.3g, $\tau_b$=%.3g s" % (ta, tb))
        # the fitted exponentials, each scaled to the P(tau) mass on its side of the split
        centres = 0.5 * (b[1:] + b[:-1])
        width = b[1] - b[0]
        below, above = centres < split, centres >= split
        for sel, decay in ((below, ta), (above, tb)):
            if np.isfinite(decay) and decay > 0 and sel.any() and Pt[sel].sum() > 0:
                shape = np.exp(-centres[sel] / decay)
                ax.semilogy(
                    centres[sel], shape * Pt[sel].sum() * width / (shape.sum() * width), color=c, ls="-", lw=0.8
                )
        if tag == "Dl0":  # the paper's SPR decay times, scaled like ours to our D_l = 0 mass on each side of the split
            for sel, decay in ((below, P("S_tau_a_dl0")), (above, P("S_tau_b_dl0"))):
                if sel.any() and Pt[sel].sum() > 0:
                    shape = np.exp(-centres[sel] / decay)
                    ax.semilogy(centres[sel], shape * Pt[sel].sum() / shape.sum(), **dict(plotting.PAPER_STYLE, lw=1.0))
    ax.axvline(split, color="0.5", ls=":", lw=1)
    ax.text(split, 1.005, f"{split:g} s", transform=ax.get_xaxis_transform(), fontsize=7, color="0.4",
            ha="center", va="bottom")  # the split named above the panel, where it hides no point
    ax.plot([], [], **dict(plotting.PAPER_STYLE, lw=1.0),
            label=rf"paper SPR $D_l$=0: $\tau_a$={P('S_tau_a_dl0'):g}, $\tau_b$={P('S_tau_b_dl0'):g} s "
                  "(scaled to ours)")
    ax.plot([], [], "k-", lw=0.8, label=rf"our fitted exponentials ($\tau<{split:g}$ s, $\tau\geq{split:g}$ s)")
    last = max(
        (data.bins_tau[t][1:][Pt > 0].max() for t, Pt in data.Ptau.items() if (Pt > 0).any()),
        default=250.0,
    )
    ax.set(
        xlabel=r"$\tau$ (s)",
        ylabel=r"$P(\tau)$ (s$^{-1}$)",
        title="(d) trapping times",
        xlim=(0, max(1.15 * last, 1.2 * split)),
    )
    lowest = min(
        (Pt[Pt > 0].min() for Pt in data.Ptau.values() if (Pt > 0).any()),
        default=1e-6,
    )
    ax.set_ylim(lowest / 5, None)  # the data's range: the fitted lines continue below it
    ax.legend(fontsize=7, loc="upper right")  # the decay leaves that corner empty
    # the experiment's decay times (Fig. 9(c)) as a note in the empty lower left, not a legend entry
    # without a line
    ax.text(0.02, 0.02, "paper experiment:\n" + rf"$\tau_a$={P('E_tau_a'):g}, $\tau_b$={P('E_tau_b'):g} s",
            transform=ax.transAxes, fontsize=7, ha="left", va="bottom")
    ax = axs[1, 0]
    ax.scatter(data.scatter_psi_ci, data.scatter_tau, s=2, c="k", alpha=0.3, rasterized=True)
    ax.axhline(split, color="0.5", ls=":", lw=1)
    # the split named beside the panel, where it hides no point
    ax.text(1.01, split, f"{split:g} s", transform=ax.get_yaxis_transform(), fontsize=7, color="0.4",
            ha="left", va="center")
    ax.set(
        yscale="log",
        xlabel=r"$|\psi_{ci}|$ (rad)",
        ylabel=r"$\tau$ (s)",
        title="(e) trapping time vs entry angle ($D_l$=0)",
    )
    ax = axs[1, 1]
    mu1, sd1, mu2, sd2, w1 = (data.mix[k] for k in ("mu1", "sd1", "mu2", "sd2", "w1"))
    ax.step(
        xc, data.Ppsic_stays["short"], where="mid", color="tab:green",
        label=rf"$\tau<{split:g}$ s: $\mu$={mu1:.2f}/{mu2:.2f}"
    )
    ax.plot(xs, w1 * gauss(xs, mu1, sd1) + (1 - w1) * gauss(xs, mu2, sd2), color="tab:green", ls=":",
            label="our two-normal fit (short)")
    lm, ls_ = data.long_mean, data.long_sd
    ax.step(
        xc,
        data.Ppsic_stays["long"],
        where="mid",
        color="tab:purple",
        label=rf"$\tau\geq{split:g}$ s: $\mu$={lm:.2f}, sd {ls_:.2f}",
    )
    ax.plot(xs, gauss(xs, lm, ls_), color="tab:purple", ls=":", label="our normal (long)")
    m1, m2, s1 = P("S_short_mu1"), P("S_short_mu2"), P("S_short_sd1")
    ax.plot(
        xs,
        0.5 * gauss(xs, m1, s1) + 0.5 * gauss(xs, m2, s1),
        **plotting.PAPER_STYLE,
        label=f"paper short: {m1:g}/{m2:g}, sd {s1:g}",
    )
    ax.plot(xs, gauss(xs, P("S_long_mean"), P("S_long_sd")), color="tab:red", ls="-.", lw=1,
            label=f"paper long: {P('S_long_mean'):g}, sd {P('S_long_sd'):g}")
    ax.set(
        xlabel=r"$\psi_c$ (rad)",
        ylabel=r"$P(\psi_c)$ (rad$^{-1}$)",
        title=rf"(f) split at $\tau$ = {split:g} s ($D_l$=0)",
    )
    top = max(*(np.nanmax(p) for p in data.Ppsic_stays.values()), 1.0)
    ax.set_ylim(0, 1.8 * top)  # room above the curves for the legend's six entries
    ax.legend(fontsize=7, loc="upper left", ncol=1)
    _alternative_note(ax, metrics, split)
    where = f"{data.side:g} mm square, Pe = {data.Pe:g}" if data.side is not None else "square"
    fig.suptitle(f"Fig. 9 replica: {where}")
    return fig

