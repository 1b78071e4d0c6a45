"""How the corner_angle target is drawn: its plot data and metrics (replicate.figures.corner_angle.measure) -> a
matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData, Tagged, TaggedFloat


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.corner_angle.measure`` hands the drawing.  By run, tagged as its metrics are
    (``a<alpha>_Pe<Pe>`` for the regular polygons, ``apex<angle>_Pe<Pe>`` for the hexagons, ``D_t<f>x`` and
    ``D_r<f>x`` for the noise runs): the lower bound on <tau> where no stay ended (s, else nan), P(psi_c - psi_bis)
    on ``bins_psi``, the pinning point (rad), the arrivals and the trapped arrivals per bin of ``bins_arrival``.
    The angles (deg), the Pe values, the polygons' side (mm), the noise factors by coefficient (``D_t``,
    ``D_r``), and per vertex role (``vertex_dt0``, ``vertex_dt1``) the share of rods still in the corner at
    ``t_vertex`` (s)."""

    alpha_deg: np.ndarray
    apex_deg: np.ndarray
    Pe: np.ndarray
    bins_psi: np.ndarray
    bins_arrival: np.ndarray
    lower_bound: TaggedFloat
    Ppsic: Tagged
    point: Tagged
    arrival_n: Tagged
    arrival_trapped: Tagged
    factors: Tagged
    still: Tagged
    t_vertex: np.ndarray
    side_mm: float | None = None



def metric_series(m, names):
    val, lo, hi = [], [], []
    for k in names:
        e = m["metrics"].get(k, {})
        val.append(np.nan if e.get("value") is None else e["value"])
        lo.append(np.nan if e.get("ci_low") is None else e["ci_low"])
        hi.append(np.nan if e.get("ci_high") is None else e["ci_high"])
    return np.array(val), np.array(lo), np.array(hi)


def _both(ax, m, key, al, ap, pe, c, label=True):
    """One Pe's series of ``key``: regular polygons (filled circles), apex hexagons (open squares)."""
    for tags, x, mk, fill, ls, who in ((f"a{{:g}}_Pe{pe:g}", al, "o", c, "-", "regular polygons"),
                                       (f"apex{{:g}}_Pe{pe:g}", ap, "s", "none", ":", "apex hexagons")):
        v, lo, hi = metric_series(m, [f"{key}_{tags.format(a)}" for a in x])
        ax.errorbar(x, v, yerr=[v - lo, hi - v], color=c, marker=mk, mfc=fill, ms=4, capsize=2, ls=ls, lw=1,
                    label=f"Pe = {pe:g}, {who}" if label else None)


def _panels_vs_angle(axs, d, m, colours):
    al, ap, pes = d.alpha_deg, d.apex_deg, d.Pe
    for ax, key, title, ylab, log in (
        (axs[0], "mean_tau", "(a) mean trapping time", r"$\langle\tau\rangle$ (s)", True),
        (axs[1], "tau_b", "(b) long-stay decay time", r"$\tau_b$ (s)", True),
        (axs[2], "trapped_share", r"(c) trapping probability, stays $\geq$ 35 s", "share of stays", False),
    ):
        for c, pe in zip(colours, pes):
            _both(ax, m, key, al, ap, pe, c, label=key == "mean_tau")
            if key == "mean_tau":  # no stay ended: the lower bound (the analysed time per rod)
                lb = np.array([d.lower_bound[f"a{a:g}_Pe{pe:g}"] for a in al], dtype=float)
                if np.isfinite(lb).any():
                    ax.plot(al, lb, color=c, marker="^", ls="none", ms=8)
        ax.set(yscale="log" if log else "linear", xlabel=r"interior angle $\alpha$ (deg)", ylabel=ylab, title=title)
        _angle_ticks(ax, al, ap)
    pe13 = 13.0 if 13.0 in pes else pes[0]
    pt = np.array([d.point[f"a{a:g}_Pe{pe13:g}"][0] for a in al])
    axs[0].plot(al, pt, color="0.4", ls="--", lw=1, label=f"point particle, exact, Pe = {pe13:g}: "
                "a check of the wall code, not a baseline for the rod")
    axs[0].plot([], [], color="0.3", marker="^", ls="none", ms=8, label="no stay ended (lower bound)")
    ax = axs[3]
    for c, pe in zip(colours, pes):
        v, lo, hi = metric_series(m, [f"corner_fraction_a{a:g}_Pe{pe:g}" for a in al])
        ax.errorbar(al, v, yerr=[v - lo, hi - v], color=c, marker="o", ms=4, capsize=2)
    ax.set(xlabel=r"interior angle $\alpha$ (deg)", ylabel="time share in the corner regions", ylim=(0, 1),
           title="(d) time in the corners (regular polygons)")
    ax.set_xticks(al)


def _angle_ticks(ax, al, ap):
    """Major ticks (labelled) at the regular polygons' angles and 100 deg, minor ones at the apex
    hexagons' (the apex angles crowd between 90 and 108 deg)."""
    from matplotlib.ticker import FixedLocator, FormatStrFormatter

    ax.xaxis.set_major_locator(FixedLocator(np.union1d(al, [100.0])))
    ax.xaxis.set_major_formatter(FormatStrFormatter("%g"))
    ax.xaxis.set_minor_locator(FixedLocator(ap))


def _angle_colours(plt, d):
    every = np.union1d(d.alpha_deg, d.apex_deg)
    cm = plt.cm.plasma(np.linspace(0.0, 0.9, len(every)))
    return {a: c for a, c in zip(every, cm)}


def _angle_key(ac: dict) -> list:
    """Legend handles for the angle colours (panels whose lines carry no label)."""
    from matplotlib.lines import Line2D

    return [Line2D([], [], color=c, lw=1.4, label=f"{a:g}$^\\circ$") for a, c in ac.items()]


def _tag(d, a, pe):
    return f"a{a:g}_Pe{pe:g}" if a in d.alpha_deg else f"apex{a:g}_Pe{pe:g}"


def _panels_arrival(axs, d, m, ac, colours):
    pes = d.Pe
    pe13 = 13.0 if 13.0 in pes else pes[0]
    pe_trap = 60.0 if 60.0 in pes else pes[-1]  # where stays >= 35 s are common at 90 degrees
    b = d.bins_psi
    mid = 0.5 * (b[1:] + b[:-1])
    for a, c in ac.items():
        axs[0].plot(mid, d.Ppsic[_tag(d, a, pe13)], color=c, lw=1.1, label=fr"$\alpha$ = {a:g}$^\circ$")
    axs[0].axvline(0.0, color="0.5", lw=0.8, ls=":")
    axs[0].set(xlabel=r"$\psi_c - \psi_{bis}$ (rad), $\psi_{bis} = (\pi - \alpha)/2$", ylabel=r"$P(\psi_c)$ (1/rad)",
               title=f"(f) heading during the stays, Pe = {pe13:g}", xlim=(-1.6, 1.6))
    axs[0].legend(fontsize=6, ncol=2)
    e = np.degrees(d.bins_arrival)
    x = 0.5 * (e[1:] + e[:-1])
    for i, (a, c) in enumerate(ac.items()):
        n = np.asarray(d.arrival_n[_tag(d, a, pe13)], float)
        axs[1].plot(x, n / max(n.sum(), 1) / (e[1] - e[0]), color=c, lw=1.1)
        half = (180.0 - a) / 2  # the holding cone, psi_c in [0, pi - alpha], is psi_bis +- this
        y = 0.97 - 0.02 * i  # axes fraction: one bar per angle, at the top
        axs[1].plot([-half, half], [y, y], color=c, lw=2, transform=axs[1].get_xaxis_transform())
        n = np.asarray(d.arrival_n[_tag(d, a, pe_trap)], float)
        k = np.asarray(d.arrival_trapped[_tag(d, a, pe_trap)], float)
        ok = n >= 10
        axs[2].plot(x[ok], k[ok] / n[ok], color=c, marker="o", ms=3, lw=1)
    axs[1].set(xlabel=r"arrival heading $\psi_c - \psi_{bis}$ at the stay's first sample (deg)",
               ylabel="share of arrivals (1/deg)", xlim=(-120, 120),
               title=f"(g) arrival heading, Pe = {pe13:g}; bars: each angle's holding cone")
    axs[2].legend(handles=_angle_key(ac), fontsize=6, ncol=2, title=r"$\alpha$", title_fontsize=7)
    axs[2].set(xlabel=r"arrival heading $\psi_c - \psi_{bis}$ (deg)", ylabel=r"P(stay $\geq$ 35 s | arrival)",
               xlim=(-120, 120), title=f"(h) trapping against arrival heading, Pe = {pe_trap:g} (bins of >= 10 stays)")
    al, ap = d.alpha_deg, d.apex_deg
    for c, pe in zip(colours, pes):
        _both(axs[3], m, "arrival_in_cone_share", al, ap, pe, c, label=False)
        _both(axs[4], m, "arrival_explained", al[al > 90], ap[ap > 90], pe, c, label=False)
    axs[3].set(xlabel=r"interior angle $\alpha$ (deg)", ylabel="share of arrivals", ylim=(-0.02, 1.02),
               title=r"(i) arrivals with the heading in the holding cone $[0, \pi - \alpha]$")
    axs[4].axhline(1.0, color="0.5", ls=":", lw=1)
    axs[4].axhline(0.0, color="0.5", ls=":", lw=1)
    axs[4].set(xlabel=r"interior angle $\alpha$ (deg)", ylabel="share of the fall from 90 deg",
               title="(j) how much of the fall of (c) the arrival heading explains", ylim=(-0.5, 1.5))
    for ax in axs[3:5]:
        _angle_ticks(ax, al, ap)


def _width(ax, d, m):
    pes = d.Pe
    v, lo, hi = metric_series(m, [f"transition_width_Pe{pe:g}" for pe in pes])
    ax.errorbar(pes, v, yerr=[v - lo, hi - v], marker="o", capsize=3, color="k")
    for pe, val in zip(pes, v):
        if not np.isfinite(val):
            ax.annotate(f"Pe {pe:g}: no step", (pe, 0), xytext=(0, 8), textcoords="offset points", fontsize=7)
    ax.set(xscale="log", xlabel="Pe", ylabel=r"20-80 % width of the fall of ln$\langle\tau\rangle$ (deg)",
           ylim=(0, None), xlim=(0.5 * min(pes), 2 * max(pes)),
           title=f"(e) width of the step, apex hexagons {min(d.apex_deg):g}-{max(d.apex_deg):g} deg")


def _panels_noise(axs, d, m, ac):
    ax = axs[0]
    for label, mk, c in (("D_t", "o", "tab:blue"), ("D_r", "s", "tab:orange")):
        f = d.factors[label]
        v, lo, hi = metric_series(m, [f"mean_tau_{label}{x:g}x" for x in f])
        ax.errorbar(f, v, yerr=[v - lo, hi - v], color=c, marker=mk, ms=5, capsize=2,
                    label=f"${label[0]}_{label[2]}$ scaled" + (" at the default $D_r$" if label == "D_t" else
                                                                " at the default $D_t$"))
    ax.set(xlabel="factor on the default coefficient", ylabel=r"$\langle\tau\rangle$ (s)", yscale="log",
           title=r"(k) which noise frees the rod, $\alpha$ = 90$^\circ$, Pe = 13")
    ax.legend(fontsize=7)
    ax = axs[1]
    tv = d.t_vertex
    al = d.alpha_deg
    for a, s0, s1 in zip(al, d.still["vertex_dt0"], d.still["vertex_dt1"]):
        ax.plot(tv, s0, color=ac[a], lw=1.4)
        ax.plot(tv, s1, color=ac[a], lw=1, ls="--")
    ax.legend(handles=_angle_key({a: ac[a] for a in al}), fontsize=6, ncol=2, title=r"$\alpha$", title_fontsize=7)
    ax.set(xlabel="time since the start at the vertex (s)", ylabel=r"share of rods never farther than $d_c$",
           ylim=(-0.02, 1.02), title="(l) started at the vertex: $D_t$ = 0 (solid), default (dashed)")
    ax = axs[2]
    for tag, mk, lab in (("Dt0", "o", "$D_t$ = 0"), ("Dt1x", "s", "default $D_t$")):
        v, lo, hi = metric_series(m, [f"vertex_heading_D_over_D_r_a{a:g}_{tag}" for a in al])
        ax.errorbar(al, v, yerr=[v - lo, hi - v], marker=mk, ms=4, capsize=2, label=lab)
    ax.axhline(1.0, color="0.5", ls=":", lw=1, label="free rotational diffusion, $D_r$")
    ax.set(xlabel=r"interior angle $\alpha$ (deg)", ylabel=r"heading diffusion at the vertex / $D_r$",
           title="(m) the heading while the head sits at the vertex")
    ax.set_xticks(al)
    ax.legend(fontsize=7)


def _plain_log_ticks(fig):
    from matplotlib.ticker import FormatStrFormatter, NullFormatter

    for ax in fig.axes:  # plain numbers on log axes ("10", not "10.0" or "10^1"), no minor labels
        for axis, scale in ((ax.xaxis, ax.get_xscale()), (ax.yaxis, ax.get_yscale())):
            if scale == "log":
                axis.set_major_formatter(FormatStrFormatter("%g"))
                axis.set_minor_formatter(NullFormatter())


def draw(data, metrics):
    """The article figure: three panels of the supplementary one, lettered (a)-(c) with the supplement's letter
    beside each -- (a) <tau> against the interior angle (SI (a)), (b) the width of the step (SI (e)), (c) the
    arrival heading (SI (g))."""
    plt = plotting.pyplot()
    fig, axs = plt.subplots(1, 3, figsize=(17, 5.2), layout="constrained")
    scratch = plt.figure()  # the panels drawn with (a) and (g) that this figure leaves out
    s = scratch.subplots(2, 5)
    colours = [plt.cm.tab10(i % 10) for i in range(len(data.Pe))]
    ac = _angle_colours(plt, data)
    _panels_vs_angle([axs[0], s[0, 1], s[0, 2], s[0, 3]], data, metrics, colours)
    _width(axs[1], data, metrics)
    _panels_arrival([s[1, 0], axs[2], s[1, 2], s[1, 3], s[1, 4]], data, metrics, ac, colours)
    plt.close(scratch)
    axs[2].legend(handles=_angle_key(ac), fontsize=7, title=r"$\alpha$", title_fontsize=8, loc="center left",
                  bbox_to_anchor=(1.01, 0.5))  # outside: the holding-cone bars fill the top
    # the legend below the panels: inside (a) it hid the lower bounds at 60 deg (issue 49)
    fig.legend(*axs[0].get_legend_handles_labels(), loc="outside lower center", ncol=5, fontsize=7)
    # the panels lettered (a)-(c) here, each naming its panel of the supplementary figure
    for ax, letter in zip(axs, "abc"):
        title = ax.get_title()
        if title.startswith("(") and ")" in title:
            was, rest = title[1:].split(")", 1)
            ax.set_title(f"({letter}){rest} [corner_angle_si ({was})]", fontsize=10)
    _plain_log_ticks(fig)
    fig.suptitle("Beyond the paper: trapping against the corner's interior angle; the full study is corner_angle_si")
    return fig


def draw_supplement(d, m):
    """Every panel of the study: (a)-(e) against the angle, (f)-(j) the heading and arrival, (k)-(m)
    the noise."""
    plt = plotting.pyplot()
    fig, axs = plt.subplots(3, 5, figsize=(26, 15), layout="constrained")
    colours = [plt.cm.tab10(i % 10) for i in range(len(d.Pe))]  # distinct hues: viridis' Pe 60 and 200 looked alike
    ac = _angle_colours(plt, d)
    _panels_vs_angle(axs[0], d, m, colours)
    _width(axs[0, 4], d, m)
    _panels_arrival(axs[1], d, m, ac, colours)
    _panels_noise(axs[2], d, m, ac)
    for ax in axs[2, 3:]:
        ax.remove()
    fig.legend(*axs[0, 0].get_legend_handles_labels(), loc="outside lower center", ncol=5, fontsize=8)
    _plain_log_ticks(fig)
    side = f" of side {d.side_mm:g} mm" if d.side_mm is not None else ""
    fig.suptitle(f"Beyond the paper: trapping against the corner's interior angle (regular polygons{side}, and "
                 "hexagons with one corner of the angle), the arrival heading, and the kind of noise")
    return fig
