"""The polygon chamber (model analogue of Fig. 1(d) and Movie S3): the rod follows the walls, is
trapped at the concave corners and does not cut across the convex one -- and what the body rule
(``dynamics`` module docstring, "Body rule") changes there.

The paper's polygon is not specified beyond "long sides 4 cm, concave and convex corners"; ours is
the L-shape of ``geometry.l_shape`` (config.yaml ``chambers.lshape40``).  Each Pe is run twice, with
the same seeds' streams: under the body rule (a step whose body a wall would cross is redrawn, the
default) and under the ends-only rule (only head and tail checked, as every earlier version of
this code).  Metrics per rule and Pe: time share of the head in the concave corners, <tau> there,
how often a wall cut the body (share of samples, deepest cut), and how often the head, arriving
along a wall at the convex corner, follows round it onto the next wall
(``observables.notch_passages``).
"""
from __future__ import annotations

import math

import numpy as np

from .. import fits, geometry, observables
from ..fits import Estimate, across_shards, metric
from .context import MeasureContext

SECTION = "corners"
CAPTION = (
    "Polygon (L-shaped) chamber, model analogue of Fig. 1(d) and Movie S3: "
    "(a) 10 min of the head and body under the body rule at Pe = 13; (b) time share in the concave corners, "
    "(c) <tau> there and (d) the share of convex-corner passages followed round onto the next wall, "
    "each with the body rule (no wall may cross the rod) and with the ends-only rule, against Pe."
)
ANALYSED = ("body_rule", "ends_only")
FRAMES = ("trajectory",)
RULES = {"body_rule": "redraw", "ends_only": "none"}
CONFIG_SCHEMA = {
    "type": "object", "additionalProperties": False,
    "required": ["chamber", "Pe", "n_shards", "lanes", "shard_duration_s", "record_interval_s", "duration_s"],
    "properties": {
        "chamber": {"type": "string"},
        "Pe": {"type": "array", "minItems": 1, "items": {"type": "number", "exclusiveMinimum": 0}},
        "n_shards": {"type": "integer", "minimum": 1},
        "lanes": {"type": "integer", "minimum": 1},
        "shard_duration_s": {"type": "number", "exclusiveMinimum": 0},
        "record_interval_s": {"type": "number", "exclusiveMinimum": 0},
        "duration_s": {"type": "number", "exclusiveMinimum": 0},
    },
}


def runs(cfg: dict, add) -> dict:
    """Per Pe one run under each rule (same name stem, so the ends-only run is its own stream)."""
    t = cfg["targets"]["polygon"]
    ch = cfg["chambers"][t["chamber"]]
    out = {}
    for role, rule in RULES.items():
        model = dict(cfg["model"], body_rule=rule)
        suffix = "" if role == "body_rule" else "_ends_only"
        out[role] = [
            add(
                f"{t['chamber']}_pe{pe:g}{suffix}",
                chamber=ch,
                Pe=pe,
                length_fluctuations=False,
                n_shards=t["n_shards"],
                duration_s=t["shard_duration_s"],
                record_interval_s=t["record_interval_s"],
                model=model,
                lanes=t["lanes"],
            )
            for pe in t["Pe"]
        ]
    pe_traj = 13.0 if 13.0 in t["Pe"] else t["Pe"][0]
    out["trajectory"] = out["body_rule"][t["Pe"].index(pe_traj)]
    return out


def _passages(a) -> Estimate:
    k, n = int(np.sum(a["notch_followed"])), int(np.sum(a["notch_entered"]))
    if n == 0:
        return Estimate(
            math.nan, math.nan, math.nan, math.nan, 0, "", "no passage of the convex corner entered along a wall"
        )
    return fits.wilson(k, n, "", "passages (observables.notch_passages), pooled over rods; Wilson 95 % CI, "
                       "se = sqrt(p(1-p)/n)")


def measure(ctx: MeasureContext, analyses, frames):
    metrics, plot = {}, {}
    pes = [ctx.experiments[e]["Pe"] for e in ctx.roles["body_rule"]]
    for role in RULES:
        for i, (pe, a) in enumerate(zip(pes, analyses[role])):
            tag = f"{role}_Pe{pe:g}"
            rc = a["region_counts"]
            metrics[f"corner_fraction_{tag}"] = metric(
                across_shards(
                    rc[:, geometry.REGION_CORNER] / rc.sum(1),
                    "",
                    "fraction of samples with the head in a concave-corner region",
                ),
                f"time share in the concave corners, {role.replace('_', ' ')}, Pe = {pe:g}",
            )
            metrics[f"mean_tau_{tag}"] = metric(
                fits.stay_mean(fits.stays_of(a), unit="s", n_resamples=ctx.analysis["stay_resamples"]),
                f"<tau> at the concave corners, {role.replace('_', ' ')}, Pe = {pe:g}")
            metrics[f"body_cut_fraction_{tag}"] = metric(
                across_shards(
                    a["body_cut_fraction"],
                    "",
                    "fraction of samples in which a wall crosses the rod's body (Chamber.body_depth > 0)",
                ),
                f"how often the convex corner cuts the body, {role.replace('_', ' ')}, Pe = {pe:g}",
            )
            depth = a["body_depth_max"]
            metrics[f"body_depth_max_{tag}"] = metric(
                Estimate(
                    float(np.max(depth)),
                    math.nan,
                    math.nan,
                    math.nan,
                    int(len(depth)),
                    "mm",
                    f"deepest cut of the body by a wall over the samples of {len(depth)} rods "
                    "(a maximum: no error estimate)",
                ),
                f"deepest cut, {role.replace('_', ' ')}, Pe = {pe:g}",
            )
            metrics[f"follow_round_{tag}"] = metric(
                _passages(a), f"share of convex-corner passages followed round, {role.replace('_', ' ')}, Pe = {pe:g}"
            )
    head, centre, tail = observables.body_points(
        frames["trajectory"], ctx.analysis["burn_in_s"], ctx.target_config["duration_s"]
    )
    plot.update(head=head, centre=centre, tail=tail, Pe=np.array(pes),
                vertices=geometry.from_spec(ctx.experiments[ctx.roles["trajectory"]]["chamber"]).vertices)
    return metrics, plot

