"""How the corner_escapes target is drawn: its plot data and metrics (replicate.figures.corner_escapes.measure)
-> a matplotlib figure."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData, Tagged, TaggedFloat
from .corner_angle import metric_series


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.corner_escapes.measure`` hands the drawing: the Kaplan-Meier survival (times
    ``km_t``, s, and shares ``km_s``) per rule and step (``<rule tag>_dt<dt>``) and of the default D_t
    (``default_Dt``); each rule's slope of the escape rate against dt (1/s^2); the rule tags in order, the
    steps (s), the runs' duration (s) and the workflow's default step (s)."""

    km_t: Tagged
    km_s: Tagged
    slope: TaggedFloat
    tags: np.ndarray
    dt_s: np.ndarray
    duration_s: float
    default_dt_s: float



def draw(data, metrics):
    plt = plotting.pyplot()
    fig, axs = plt.subplots(1, 3, figsize=(19, 6.2), layout="constrained")
    tags = [str(t) for t in data.tags]
    dts = data.dt_s
    dflt = data.default_dt_s
    cm = plt.cm.tab10(np.arange(len(tags)) % 10)
    ax = axs[0]
    show = float(np.min(dts))  # the finest step: the closest to dt -> 0
    for c, tag in zip(cm, tags):
        tt, ss = data.km_t[f"{tag}_dt{show:g}"], data.km_s[f"{tag}_dt{show:g}"]
        ax.step(np.r_[0.0, tt], np.r_[1.0, ss], where="post", color=c, lw=1.3, label=tag.replace("_", " "))
        rate = metrics["metrics"][f"escape_rate_{tag}_dt{show:g}"]["value"]
        x = np.linspace(0.0, data.duration_s, 100)
        ax.plot(x, np.exp(-rate * x), color=c, ls="--", lw=0.8)
    ax.step(np.r_[0.0, data.km_t["default_Dt"]], np.r_[1.0, data.km_s["default_Dt"]], where="post", color="0.4", lw=2,
            label="default $D_t$ (default rule)")
    ax.set(yscale="log", ylim=(5e-3, 1.05), xlabel="time since the start at the vertex (s)",
           ylabel="share of rods still within $d_c$ (Kaplan-Meier)",
           title=f"(a) survival in the corner, $D_t$ = 0, dt = {show:g} s (dashed: one exponential rate)")
    ax.legend(fontsize=7, loc="lower left")
    ax = axs[1]
    xs = np.linspace(0.0, dts.max() * 1.05, 20)
    for c, tag in zip(cm, tags):
        v, lo, hi = metric_series(metrics, [f"escape_rate_{tag}_dt{dt:g}" for dt in dts])
        ax.errorbar(dts, v, yerr=[v - lo, hi - v], color=c, marker="o", ms=4, capsize=2, ls="none")
        e = metrics["metrics"][f"escape_rate_{tag}_dt0"]
        ax.errorbar([0.0], [e["value"]], yerr=[[e["value"] - e["ci_low"]], [e["ci_high"] - e["value"]]], color=c,
                    marker="s", mfc="none", capsize=2)
        ax.plot(xs, e["value"] + data.slope[tag] * xs, color=c, lw=0.8, ls=":")
    ax.axvline(dflt, color="0.6", lw=0.8, ls="--")
    ax.set(xlabel="time step dt (s); dashed: the workflow's default", ylabel="escape rate (1/s)", ylim=(0, None),
           title="(b) escape rate against dt, the weighted line to dt -> 0 (open squares)")
    ax = axs[2]
    v, lo, hi = metric_series(metrics, [f"escape_mean_{tag}_dt0" for tag in tags])
    y = np.arange(len(tags))
    hi = np.where(np.isfinite(hi), hi, np.nanmax(np.r_[hi[np.isfinite(hi)], v]) * 10)
    ax.errorbar(v, y, xerr=[v - lo, hi - v], fmt="o", color="k", capsize=3)
    ref = metrics["metrics"]["escape_mean_default_Dt"]
    ax.axvspan(ref["ci_low"], ref["ci_high"], color="0.8", label=f"default $D_t$: {ref['value']:.3g} s")
    ax.set_yticks(y, [t.replace("_", " ") for t in tags], fontsize=8)
    ax.set(xscale="log", xlabel="mean escape time 1/rate at dt -> 0 (s)",
           title="(c) escape without translational noise, by rule")
    ax.legend(fontsize=8)
    fig.suptitle("Beyond the paper: rods started at the vertex of the 90 deg corner with $D_t$ = 0, every rule")
    return fig
