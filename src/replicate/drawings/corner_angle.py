"""How the corner_angle target is drawn: its plot data and metrics (replicate.figures.corner_angle.measure) -> a
matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

import numpy as np

from .. import plotting


def _series(m, names):
    val, lo, hi = [], [], []
    for k in names:
        e = m["metrics"].get(k, {})
        val.append(np.nan if e.get("value") is None else e["value"])
        lo.append(np.nan if e.get("ci_low") is None else e["ci_low"])
        hi.append(np.nan if e.get("ci_high") is None else e["ci_high"])
    return np.array(val), np.array(lo), np.array(hi)


def draw(d, m):
    plt = plotting.pyplot()
    fig, axs = plt.subplots(2, 3, figsize=(14, 8))
    al, pes = d["alpha_deg"], d["Pe"]
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, len(pes)))
    for ax, key, j, title, ylab in ((axs[0, 0], "mean_tau", 0, r"(a) mean trapping time", r"$\langle\tau\rangle$ (s)"),
                                    (axs[0, 1], "tau_b", 1, r"(b) long-stay decay time", r"$\tau_b$ (s)")):
        for c, pe in zip(colours, pes):
            v, lo, hi = _series(m, [f"{key}_a{a:g}_Pe{pe:g}" for a in al])
            ax.errorbar(al, v, yerr=[v - lo, hi - v], color=c, marker="o", ms=4, capsize=2, label=f"rod, Pe = {pe:g}")
            if key == "mean_tau":  # no stay ended: the lower bound (the analysed time per rod)
                lb = np.array([d[f"lower_bound_a{a:g}_Pe{pe:g}"] for a in al], dtype=float)
                if np.isfinite(lb).any():
                    ax.plot(
                        al,
                        lb,
                        color=c,
                        marker="^",
                        ls="none",
                        ms=8,
                        label=f"rod, Pe = {pe:g}: no stay ended (lower bound)",
                    )
            pt = np.array([d[f"point_a{a:g}_Pe{pe:g}"][j] for a in al])
            ax.plot(al, pt, color=c, ls="--", lw=1, label=f"point, exact, Pe = {pe:g}")
        ax.set(yscale="log", xlabel=r"interior angle $\alpha$ (deg)", ylabel=ylab, title=title)
        ax.set_xticks(al)
    ax = axs[0, 2]
    pe13 = 13.0 if 13.0 in pes else pes[0]
    cm = plt.cm.plasma(np.linspace(0.0, 0.85, len(al)))
    b = d["bins_psi"]
    mid = 0.5 * (b[1:] + b[:-1])
    for c, a in zip(cm, al):
        ax.plot(mid, d[f"Ppsic_a{a:g}_Pe{pe13:g}"], color=c, lw=1.2, label=fr"$\alpha$ = {a:g}$^\circ$")
    ax.axvline(0.0, color="0.5", lw=0.8, ls=":")
    ax.set(xlabel=r"$\psi_c - \psi_{bis}$ (rad), $\psi_{bis} = (\pi - \alpha)/2$", ylabel=r"$P(\psi_c)$ (1/rad)",
           title=f"(c) orientation in the corner, Pe = {pe13:g}", xlim=(-1.6, 1.6))
    ax.legend(fontsize=7)
    ax = axs[1, 0]
    for c, pe in zip(colours, pes):
        v, lo, hi = _series(m, [f"corner_fraction_a{a:g}_Pe{pe:g}" for a in al])
        ax.errorbar(al, v, yerr=[v - lo, hi - v], color=c, marker="o", ms=4, capsize=2, label=f"Pe = {pe:g}")
    ax.set(
        xlabel=r"interior angle $\alpha$ (deg)",
        ylabel="time share in the corner regions",
        title="(d) time in the corners",
        ylim=(0, 1),
    )
    ax.set_xticks(al)
    ax.legend(fontsize=7)
    ax = axs[1, 1]
    for label, mk, c in (("D_t", "o", "tab:blue"), ("D_r", "s", "tab:orange")):
        f = d[f"factors_{label}"]
        v, lo, hi = _series(m, [f"mean_tau_{label}{x:g}x" for x in f])
        ax.errorbar(
            f,
            v,
            yerr=[v - lo, hi - v],
            color=c,
            marker=mk,
            ms=5,
            capsize=2,
            label=f"${label[0]}_{label[2]}$ scaled"
            + (" at the default $D_r$" if label == "D_t" else " at the default $D_t$"),
        )
    ax.set(xlabel="factor on the default coefficient", ylabel=r"$\langle\tau\rangle$ (s)", yscale="log",
           title=r"(e) which noise frees the rod, $\alpha$ = 90$^\circ$, Pe = 13")
    ax.legend(fontsize=7)
    ax = axs[1, 2]
    tv = d["t_vertex"]
    for c, a, s0, s1 in zip(cm, al, d["still_vertex_dt0"], d["still_vertex_dt1"]):
        ax.plot(tv, s0, color=c, lw=1.4, label=fr"$\alpha$ = {a:g}$^\circ$")
        ax.plot(tv, s1, color=c, lw=1, ls="--")
    ax.set(
        xlabel="time since the start at the vertex (s)",
        ylabel=r"share of rods never farther than $d_c$",
        ylim=(-0.02, 1.02),
        title="(f) started at the vertex: $D_t$ = 0 (solid), default (dashed);\ncolours as (c)",
    )
    fig.legend(*axs[0, 0].get_legend_handles_labels(), loc="outside lower center", ncol=4, fontsize=8)
    fig.suptitle(
        "Beyond the paper: trapping against the corner's interior angle (regular polygons, side 40 mm) and the kind of "
        "noise"
    )
    return fig

