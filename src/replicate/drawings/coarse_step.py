"""How the coarse_step target is drawn (replicate.coarse_step's metrics -> a matplotlib figure):
<tau>(Pe 13), Pe(37 s), tau_a and tau_b against dt, one line per fixed reading, the paper's bands."""
from __future__ import annotations

from .. import paper, plotting


def draw(scan: dict, v_r: float, l_r: float):
    """``scan``: the scan's file (results/readings/coarse_step.json): its metrics, readings, steps and design."""
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    metrics, readings, dts, d = scan["metrics"], scan["readings"], scan["dts"], scan["design"]
    PE_MAIN, LEVEL_S, FIXED_S, D_C_MM = d["Pe_main"], d["level_s"], d["fixed_sample_s"], d["d_c_mm"]
    c = d["chamber"]
    where = f"{c['size_mm']:g} mm {c['shape']}" if c.get("size_mm") is not None else f"{c['shape']} chamber"

    plt = plotting.pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10.5, 8.0), sharex=True)
    panels = (("tau13", "S_tau_pe13", rf"$\langle\tau\rangle$ at Pe {PE_MAIN:g} (s)"),
              ("pe37", "S_pe_at_37s", rf"Pe at $\langle\tau\rangle$ = {LEVEL_S:g} s"),
              ("tau_a", "S_tau_a_dl0", rf"$\tau_a$ at Pe {PE_MAIN:g} (s)"),
              ("tau_b", "S_tau_b_dl0", rf"$\tau_b$ at Pe {PE_MAIN:g} (s)"))
    colours = ("k", "k", "tab:blue", "tab:blue", "tab:orange", "tab:orange")  # a rule's two samplings: one colour
    styles = ("o-", "s--", "o-", "s--", "o-", "s--")  # every step: filled line; the fixed sampling: dashed
    for ax, (q, claim, label) in zip(axes.flat, panels):
        c = paper.entry(claim)
        tol = float(c.get("tolerance") or 0.0)
        ax.axhspan(c["paper"] - tol, c["paper"] + tol, **plotting.BAND,
                   label=f"paper {c['paper']:g} $\\pm$ {tol:.2g} (tolerance)")
        for colour, style, name in zip(colours, styles, readings):
            ms = [metrics.get(f"{q}[{name}, dt={dt:.6g}]") or {} for dt in dts]
            x = [dt for dt, m in zip(dts, ms) if m.get("value") is not None]
            y = [m["value"] for m in ms if m.get("value") is not None]
            lo = [m["value"] - (m["ci_low"] if m.get("ci_low") is not None else m["value"])
                  for m in ms if m.get("value") is not None]
            hi = [(m["ci_high"] if m.get("ci_high") is not None else m["value"]) - m["value"]
                  for m in ms if m.get("value") is not None]
            ax.errorbar(x, y, yerr=[lo, hi], fmt=style, ms=3, color=colour, label=name,
                        mfc=colour if style.startswith("o") else "white")
        ax.set(xscale="log", yscale="log", ylabel=label)
        ax.yaxis.set_major_formatter(ScalarFormatter())  # plain numbers, not "2x10^1"
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.xaxis.set_major_formatter(ScalarFormatter())
        if q == "pe37":
            ax.text(0.02, 0.03, f"no point: <tau> stays below {LEVEL_S:g} s up to the sweep's last Pe; at the sweep's "
                    f"first Pe:\n<tau> is above {LEVEL_S:g} s there already (a bound)", transform=ax.transAxes,
                    fontsize=7, color="0.3")
        top = ax.secondary_xaxis("top", functions=(lambda t: v_r * t / l_r, lambda u: u * l_r / v_r))
        top.set_xlabel(r"$v_r\,dt / l_r$")
    for ax in axes[1]:
        ax.set_xlabel("time step dt (s)")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=3, fontsize=7, frameon=False)
    fig.suptitle("The coarse-step family against dt: sampled every step (filled) or every whole multiple of dt "
                 f"nearest {FIXED_S:g} s (open), any exit ends a stay, d_c {D_C_MM:g} mm, {where} "
                 "(95 % CIs)", fontsize=9)
    return fig
