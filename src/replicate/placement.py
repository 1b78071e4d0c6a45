"""Whether a rod can be placed in a chamber: checked before any job (``replicate.plan``), so that a
chamber that fits the rod only along a diagonal is refused with a reason instead of failing after
100,000 tries inside a simulation.  Units: mm."""
from __future__ import annotations

import functools

import numpy as np

from .geometry import from_spec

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


@functools.lru_cache(maxsize=1024)
def _rod_fits(spec_json: str, l_r: float) -> bool:
    import json

    ch = from_spec(json.loads(spec_json))
    longest, _, r = ch.fit_disc()
    if not l_r < longest:
        return False
    x0, y0, x1, y1 = ch.bounding_box
    if r > l_r / 2 and np.pi * (r - l_r / 2) ** 2 / ((x1 - x0) * (y1 - y0)) >= MIN_PLACEMENT_SHARE:
        return True
    return _placement_share(spec_json, l_r) >= MIN_PLACEMENT_SHARE
