"""Whether a rod can be placed in a chamber: checked before any job (``replicate.plan``), so that a
chamber that fits the rod only along a diagonal is refused with a reason instead of failing after
100,000 tries inside a simulation.  Units: mm."""
from __future__ import annotations

import functools

import numpy as np

from .geometry import KIND_CIRCLE, from_spec

#: a chamber fits a rod when a uniform placement (random_initial_state's: centre in the bounding box,
#: uniform angle) puts both ends inside at least this often: its 100,000 tries then fail with a
#: probability below e^-10; a rod that fits only along a diagonal (a 10.61-mm square for 15 mm)
#: is refused before any job instead of failing after them
MIN_PLACEMENT_SHARE = 1e-4
#: uniform placements drawn to estimate the share (fixed stream: the verdict is reproducible)
PLACEMENT_SAMPLES = 100_000


def placement_share(chamber_spec: dict, l_r: float) -> float:
    """Share of uniform placements (centre in the bounding box, angle uniform) with both ends of a rod
    of length ``l_r`` inside the chamber: a Monte Carlo estimate from a fixed stream."""
    import json

    return _placement_share(json.dumps(chamber_spec, sort_keys=True), float(l_r))


@functools.lru_cache(maxsize=256)
def _placement_share(spec_json: str, l_r: float) -> float:
    import json

    ch = from_spec(json.loads(spec_json))
    rng = np.random.default_rng(20261219)  # fixed: a feasibility estimate, not a simulation stream
    x0, y0, x1, y1 = ch.bounding_box
    n = PLACEMENT_SAMPLES
    c = np.stack([rng.uniform(x0, x1, n), rng.uniform(y0, y1, n)], -1)
    th = rng.uniform(-np.pi, np.pi, n)
    e = 0.5 * l_r * np.stack([np.cos(th), np.sin(th)], -1)
    return float(np.mean(ch.contains(c + e, tol=0.0) & ch.contains(c - e, tol=0.0)))


def rod_fits(chamber_spec: dict, l_r: float) -> bool:
    """Whether a straight rod of length l_r can be placed in the chamber: shorter than its diameter
    (longest vertex distance) and placed with both ends inside by at least
    :data:`MIN_PLACEMENT_SHARE` of uniform placements (:func:`placement_share`).

    The Monte Carlo estimate is skipped where a lower bound already clears the threshold: a rod
    centred within r - l_r/2 of a point at distance r from every wall fits at every angle, so the
    share is at least pi (r - l_r/2)^2 / (bounding-box area)."""
    import json

    return _rod_fits(json.dumps(chamber_spec, sort_keys=True), float(l_r))


def _wall_distance(v: np.ndarray, p: np.ndarray) -> float:
    """Distance (mm) from the point ``p`` to the nearest of the closed polygon ``v``'s edges."""
    a, b = v, np.roll(v, -1, axis=0)
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    return float(np.min(np.hypot(*(a + t[:, None] * ab - p).T)))


@functools.lru_cache(maxsize=1024)
def _rod_fits(spec_json: str, l_r: float) -> bool:
    import json

    ch = from_spec(json.loads(spec_json))
    if ch.kind == KIND_CIRCLE:
        longest = 2 * ch.radius
        r, centre = ch.radius, np.zeros(2)
    else:
        v = ch.vertices
        longest = np.max(np.hypot(*(v[:, None, :] - v[None, :, :]).transpose(2, 0, 1)))
        centre = v.mean(axis=0)
        r = _wall_distance(v, centre) if ch.contains(centre[None], tol=0.0)[0] else 0.0
    if not l_r < longest:
        return False
    x0, y0, x1, y1 = ch.bounding_box
    if r > l_r / 2 and np.pi * (r - l_r / 2) ** 2 / ((x1 - x0) * (y1 - y0)) >= MIN_PLACEMENT_SHARE:
        return True
    return _placement_share(spec_json, l_r) >= MIN_PLACEMENT_SHARE
