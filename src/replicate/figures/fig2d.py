"""Fig. 2(d), model analogue: area-normalised probability of the head in the corner, boundary and
centre regions of squares with l_r/l = 2, 1, 0.5 at Pe = 13 (Sec. observations in a square)."""
from __future__ import annotations

import math

import numpy as np

from .. import plotting
from ..fits import across_shards, metric, not_comparable
from ..geometry import rod_fits

SECTION = "diffusion"
CAPTION = ("Model analogue of Fig. 2(d): area-normalised probability of the head in the corner, boundary and centre regions for "
           "l_r/l = 2, 1, 0.5 (Pe = 13). A rigid rod with l_r/l = 2 does not fit in the square.")
ANALYSED = ("squares",)
FRAMES = ()


def runs(cfg: dict, add) -> dict:
    """One square of side l_r / ratio per ratio; None where a rigid rod cannot fit (not simulable)."""
    f2 = cfg["targets"]["fig2d"]
    l_r = cfg["model"]["l_r_mm"]
    out = []
    for ratio in f2["lr_over_l"]:
        side = l_r / ratio
        ch = {"shape": "square", "size_mm": side}
        out.append(add(f"square{side:g}_pe{f2['Pe']:g}", ch, f2["Pe"], None, False, f2["n_shards"], f2["shard_duration_s"],
                       f2["record_interval_s"], lanes=f2["lanes"]) if rod_fits(ch, l_r) else None)
    return {"squares": out}


def measure(p, A, F):
    l_r = p["model"]["l_r_mm"]
    metrics, probs, los, his = {}, [], [], []
    ratios = p["target_config"]["lr_over_l"]
    for ratio, a in zip(ratios, A["squares"]):
        side = l_r / ratio
        if a is None:
            why = f"a rigid rod of l_r = {l_r:g} mm does not fit in a {side:g} mm square (diagonal {side * math.sqrt(2):.3g} mm)"
            for r in ("corner", "boundary", "centre"):
                metrics[f"P_{r}_lr_over_l{ratio:g}"] = metric(not_comparable("", why), f"area-normalised probability of the head in the {r} "
                                                              f"region, l_r/l = {ratio:g}")
            probs.append([np.nan] * 3)
            los.append([np.nan] * 3)
            his.append([np.nan] * 3)
            continue
        areas = a["region_areas"]
        rc = a["region_counts"].astype(float)
        dens = rc / rc.sum(1, keepdims=True) / areas
        pr = dens / dens.sum(1, keepdims=True)  # per shard, area-normalised (Fig. 2(c,d))
        pooled = (rc.sum(0) / rc.sum() / areas) / (rc.sum(0) / rc.sum() / areas).sum()
        row, lo_, hi_ = [], [], []
        for j, r in enumerate(("centre", "boundary", "corner")):
            est = across_shards(pr[:, j], "", f"area-normalised occupancy of the {r} region (fractions / areas, normalised)", float(pooled[j]))
            metrics[f"P_{r}_lr_over_l{ratio:g}"] = metric(est, f"area-normalised probability of the head in the {r} region, l_r/l = {ratio:g}")
            row.append(est.value)
            lo_.append(est.ci_low)
            hi_.append(est.ci_high)
        probs.append(row)
        los.append(lo_)
        his.append(hi_)
    plot = {"ratios": np.array(ratios), "P": np.array(probs), "lo": np.array(los), "hi": np.array(his)}
    return metrics, plot


def draw(d, m):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(5, 3.4))
    names = ("centre", "boundary", "corner")
    w = 0.25
    for i, r in enumerate(d["ratios"]):
        P, lo, hi = d["P"][i], d["lo"][i], d["hi"][i]
        x = np.arange(3) + (i - 1) * w
        if np.all(np.isnan(P)):
            ax.text(x[1], 0.05, "rod does\nnot fit", ha="center", fontsize=7, rotation=90)
            continue
        ax.bar(x, P, width=w, yerr=[P - lo, hi - P], capsize=2, label=f"$l_r/l$ = {r:g}")
    ax.set_xticks(range(3), names)
    ax.set(ylabel="area-normalised probability of the head", title="Fig. 2(d), model analogue (Pe = 13)", ylim=(0, 1))
    ax.text(2, 0.95, "paper (experiment):\nhead localised at corners", ha="center", va="top", fontsize=7, color="tab:red")
    ax.legend(loc="upper left")
    return fig
