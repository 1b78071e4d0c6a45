"""Fig. 2(d), model analogue: area-normalised probability of the head in the corner, boundary and
centre regions of squares with l_r/l = 2, 1, 0.5 at Pe = 13 (Sec. observations in a square)."""
from __future__ import annotations

import math

import numpy as np

from ..fits import across_shards, metric, not_comparable
from ..placement import rod_fits
from .context import MeasureContext, entry_schema
from .fig5 import record_interval_errors

SECTION = "diffusion"
CAPTION = (
    "Model analogue of Fig. 2(d): area-normalised probability of the head in the corner, "
    "boundary and centre regions for l_r/l = 2, 1, 0.5 (Pe = 13), in squares of side l = l_r/(l_r/l) = 7.5, "
    "15 and 30 mm for our 15 mm rod (the paper's chambers are 10, 20 and 40 mm for its 20 mm worms).  "
    "We keep the paper's ratios, not its sizes: "
    "the ratio sets what the figure is about (whether the body spans a wall, fits across the chamber, can turn in it), "
    "and at fixed Pe the rod's dynamics in its own units are unchanged.  "
    "A rigid rod with l_r/l = 2 does not fit in its square (diagonal 10.6 mm < 15 mm): no bar."
)
ANALYSED = ("squares",)
FRAMES = ()


#: JSON schema of ``targets.fig2d``
CONFIG_SCHEMA = entry_schema(
    lr_over_l={"$ref": "#/definitions/pos_list"},
    Pe={"$ref": "#/definitions/pos"},
    n_shards={"$ref": "#/definitions/posint"},
    lanes={"type": "integer", "minimum": 1, "maximum": 4096},
    shard_duration_s={"$ref": "#/definitions/pos"},
    record_interval_s={"$ref": "#/definitions/pos"},
)


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``targets.fig2d``: frames that the sampling interval is a whole number of."""
    return record_interval_errors(cfg, "fig2d")


def runs(cfg: dict, add) -> dict:
    """One square of side l_r / ratio per ratio; None where a rigid rod cannot fit (not simulable)."""
    f2 = cfg["targets"]["fig2d"]
    l_r = cfg["model"]["l_r_mm"]
    out = []
    for ratio in f2["lr_over_l"]:
        side = l_r / ratio
        ch = {"shape": "square", "size_mm": side}
        out.append(
            add(
                f"square{side:g}_pe{f2['Pe']:g}",
                chamber=ch,
                Pe=f2["Pe"],
                length_fluctuations=False,
                n_shards=f2["n_shards"],
                duration_s=f2["shard_duration_s"],
                record_interval_s=f2["record_interval_s"],
                lanes=f2["lanes"],
            )
            if rod_fits(ch, l_r)
            else None
        )
    return {"squares": out}


def measure(ctx: MeasureContext, analyses, frames):
    l_r = ctx.model["l_r_mm"]
    metrics, probs, los, his = {}, [], [], []
    ratios = ctx.target_config["lr_over_l"]
    for ratio, a in zip(ratios, analyses["squares"]):
        side = l_r / ratio
        if a is None:
            diag = side * math.sqrt(2)
            why = f"a rigid rod of l_r = {l_r:g} mm does not fit in a {side:g} mm square (diagonal {diag:.3g} mm)"
            for r in ("corner", "boundary", "centre"):
                metrics[f"P_{r}_lr_over_l{ratio:g}"] = metric(
                    not_comparable("", why),
                    f"area-normalised probability of the head in the {r} region, l_r/l = {ratio:g}",
                )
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
            est = across_shards(
                pr[:, j],
                "",
                f"area-normalised occupancy of the {r} region (fractions / areas, normalised)",
                float(pooled[j]),
            )
            metrics[f"P_{r}_lr_over_l{ratio:g}"] = metric(
                est, f"area-normalised probability of the head in the {r} region, l_r/l = {ratio:g}"
            )
            row.append(est.value)
            lo_.append(est.ci_low)
            hi_.append(est.ci_high)
        probs.append(row)
        los.append(lo_)
        his.append(hi_)
    plot = {"ratios": np.array(ratios), "P": np.array(probs), "lo": np.array(los), "hi": np.array(his)}
    return metrics, plot

