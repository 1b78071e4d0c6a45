"""Movies S4-S6 (SI, "Movies"): animations of the SPR model in the circle (R = 20 mm), the square
(l = 40 mm) and the polygon, l_r = 15 mm, 600 s of simulated time at 4 frames per second, played
at 40 fps.

The movies are drawn from frames a simulation recorded (``replicate.animation``; nothing is
simulated again to draw them): one rod per movie, a run of its own (burn-in plus 600 s, frames every
0.25 s, a fraction of a second of kernel time; the main runs record every 0.1 s, which has no frame
at t = 200.25 s).  The plan would reuse any run of the same physics whose frames contain the
movie's.  Pe: the paper does not say at which Pe its animations ran; we use each chamber's main
simulations' (circle: Pe = 9.5 at v_r = 1.25 mm/s as the paper's circle simulations; square and
polygon: Pe = 13), set in config.yaml ``targets.movies``.

This module measures what a viewer sees in each movie (time share of the head in the corner and
boundary regions over the 600 s, with an error from the spread over 60 s blocks of the one rod) and
draws the contact sheet (the three poster frames, figure ``movies``); the movies are encoded by
the rule ``render_movies`` (workflow/rules/movies.smk) from this target's plot data.
"""
from __future__ import annotations

import json
import math

import numpy as np

from .. import animation, geometry, observables
from ..base import multiple
from ..fits import Estimate, metric, units
from .context import MeasureContext

SECTION = "movies"
CAPTION = (
    "Movies S4-S6: the SPR model in the circle (R = 20 mm, Pe = 9.5), "
    "the square (l = 40 mm, Pe = 13) and the polygon (L-shape, long sides 40 mm, Pe = 13), l_r = 15 mm; "
    "600 s at 4 fps, played at 40 fps.  Poster frames (the last frame of each movie): "
    "the rod (black) with its head (red), the head's trail over the last 30 s, boundary region blue, "
    "concave-corner regions orange."
)
ANALYSED = ()
FRAMES = ("S4", "S5", "S6")
MOVIES = FRAMES
_NAMES = {"circle": "circle", "square": "square", "lshape": "polygon"}
CONFIG_SCHEMA = {
    "type": "object", "additionalProperties": False,
    "required": ["movies", "duration_s", "frame_interval_s", "fps", "trail_s", "px_per_mm", "block_s"],
    "properties": {
        "movies": {
            "type": "object", "additionalProperties": False, "required": list(MOVIES),
            "properties": {m: {
                "type": "object", "additionalProperties": False, "required": ["chamber", "Pe"],
                "properties": {"chamber": {"type": "string"}, "Pe": {"type": "number", "exclusiveMinimum": 0},
                               "v_r_mm_s": {"type": "number", "exclusiveMinimum": 0}}} for m in MOVIES},
        },
        "duration_s": {"type": "number", "exclusiveMinimum": 0},
        "frame_interval_s": {"type": "number", "exclusiveMinimum": 0},
        "fps": {"type": "number", "exclusiveMinimum": 0},
        "trail_s": {"type": "number", "exclusiveMinimum": 0},
        "px_per_mm": {"type": "number", "minimum": 2, "maximum": 40},
        "block_s": {"type": "number", "exclusiveMinimum": 0},
    },
}


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``targets.movies``: each movie's chamber is declared, and the
    error of a share needs at least two blocks of at least one frame each."""
    t, msgs = cfg["targets"]["movies"], []
    for m in MOVIES:
        ch = t["movies"][m]["chamber"]
        if ch not in cfg["chambers"]:
            msgs.append(
                f"config key targets.movies.movies.{m}.chamber: got {ch!r}, allowed: "
                f"a chamber declared under chambers: {sorted(cfg['chambers'])}"
            )
    if not t["frame_interval_s"] <= t["block_s"] <= t["duration_s"] / 2:
        msgs.append(
            f"config key targets.movies.block_s: got {t['block_s']!r} s, allowed: "
            f"from targets.movies.frame_interval_s = {t['frame_interval_s']!r} s "
            f"to half of targets.movies.duration_s = {t['duration_s']!r} s "
            "(the shares' error is the spread over at least two blocks of at least one frame)"
        )
    return msgs


def start(burn_in: float, interval: float) -> float:
    """When a movie starts (s): the first frame at or after the burn-in (the burn-in itself under
    config.yaml, whose 200 s are whole 0.25-s frames; a coarse reading's step can make it not one)."""
    return burn_in if multiple(burn_in, interval) else interval * math.ceil(burn_in / interval - 1e-9)


def runs(cfg: dict, add) -> dict:
    """One single-rod run per movie, from t = 0 to its start plus its duration, frames at its
    interval; the plan reuses a run of the same physics recorded at least as finely (the circle's
    and square's)."""
    t = cfg["targets"]["movies"]
    burn = start(cfg["analysis"]["burn_in_s"], t["frame_interval_s"])
    out = {}
    for m in MOVIES:
        mv = t["movies"][m]
        out[m] = add(
            f"movie_{mv['chamber']}_pe{mv['Pe']:g}",
            chamber=cfg["chambers"][mv["chamber"]],
            Pe=mv["Pe"],
            v_r=mv.get("v_r_mm_s"),
            length_fluctuations=False,
            n_shards=1,
            duration_s=burn + t["frame_interval_s"] * round(t["duration_s"] / t["frame_interval_s"]),  # whole frames
            record_interval_s=t["frame_interval_s"],
        )
    return out


def outputs(cfg: dict, root: str = "results") -> list[str]:
    """The files besides the figure and metrics that this target builds under ``root`` (rule render_movies)."""
    return [f"{root}/movies/{m}.{ext}" for m in MOVIES for ext in ("mp4", "png", "json")]


def _share(region: np.ndarray, which: int, per_block: int) -> Estimate:
    """Time share of samples in region ``which``; se from the spread of the share over blocks of at
    least ``per_block`` frames and at least 5 integrated autocorrelation times of the in-region series
    (replicate.fits.units; one rod, so blocks are the only replicates); no interval from fewer than 16."""
    inside = (region == which).astype(float)
    tau = units.integrated_time([inside])
    per_block = max(int(per_block), int(math.ceil(units.BLOCK_TIMES * tau)))
    k = len(inside) // per_block
    v = float(inside.mean())
    what = (f"share of the {len(inside)} movie frames; blocks of {per_block} frames (>= 5 x tau_int = "
            f"{tau:.1f} frames; one rod, so blocks are the only replicates)")
    if not units.enough(k):
        return Estimate(v, math.nan, math.nan, math.nan, len(inside), "",
                        what + "; " + units.refusal("the movie's time share", k, "blocks"), n_of="frames", units=k)
    b = inside[: k * per_block].reshape(k, per_block).mean(1)
    se = float(b.std(ddof=1) / math.sqrt(k))
    return Estimate(v, se, v - 1.96 * se, v + 1.96 * se, len(inside), "", what + f"; se from {k} blocks",
                    n_of=f"frames ({k} blocks)", units=k)


def measure(ctx: MeasureContext, analyses, frames):
    t = ctx.target_config
    dur, dt = t["duration_s"], t["frame_interval_s"]
    burn = start(ctx.analysis["burn_in_s"], dt)
    d_c = ctx.analysis["d_c_mm"]
    metrics = {}
    plot = {k: {} for k in ("head", "tail", "t", "chamber", "title")}  # read by replicate.drawings.movies.Plot
    for m in MOVIES:
        exp = ctx.roles[m]
        spec = ctx.experiments[exp]
        fr = frames[m]
        idx = animation.frames_at(fr["t"], burn, dur, dt)
        sub = {k: fr[k][idx] for k in ("t", "theta", "centre", "length")}
        head, _, tail = observables.body_points(sub, burn, dur)
        ch = geometry.from_spec(spec["chamber"])
        reg, _ = ch.region(head, d_c)
        per_block = max(1, int(round(t["block_s"] / dt)))
        if len(ch.corner_points):  # (a circle has none)
            metrics[f"{m}_corner_share"] = metric(
                _share(reg, geometry.REGION_CORNER, per_block),
                f"{m}: time share of the head in the concave-corner regions",
            )
        metrics[f"{m}_boundary_share"] = metric(
            _share(reg, geometry.REGION_BOUNDARY, per_block), f"{m}: time share of the head in the boundary region"
        )
        metrics[f"{m}_frames"] = metric(
            Estimate(
                float(len(idx)),
                0.0,
                float(len(idx)),
                float(len(idx)),
                len(idx),
                "",
                f"frames of the movie: every {dt:g} s from t = {burn:g} s for {dur:g} s (exact)",
            ),
            f"{m}: frames",
        )
        plot["head"][m], plot["tail"][m], plot["t"][m] = head, tail, sub["t"]
        plot["chamber"][m] = np.array(json.dumps(spec["chamber"]))
        plot["title"][m] = np.array(f"{m}: {_NAMES.get(spec['chamber']['shape'], spec['chamber']['shape'])}, "
                                      f"Pe = {spec['Pe']:g}, l_r = {spec['model']['l_r']:g} mm")
    plot.update(
        interval=dt, d_c=d_c, trail_s=t["trail_s"], px_per_mm=t["px_per_mm"]
    )
    return metrics, plot


def scene(d, movie: str) -> animation.Scene:
    """The movie's frames as rule render_movies and the contact sheet draw them (``d``: the plot data, a
    ``replicate.drawings.movies.Plot``)."""
    ch = geometry.from_spec(json.loads(str(d.chamber[movie])))
    return animation.scene(ch, d.head[movie], d.tail[movie], d.interval, d.d_c, str(d.title[movie]),
                           px_per_mm=d.px_per_mm, trail_s=d.trail_s)

