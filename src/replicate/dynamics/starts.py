"""Start states: uniform placements with both ends inside (and no wall across the body), the
vertex start of the corner-angle study, and the checks of a given start.  Units: mm, rad.
"""
from __future__ import annotations

import math

import numpy as np

from ..geometry import Chamber
from ..walls import body_crosses
from .model import RodModel


def random_initial_state(
    chamber: Chamber, model: RodModel, rng: np.random.Generator, max_tries: int = 100_000
) -> np.ndarray:
    """Uniform centre in the bounding box and uniform angle, redrawn until head and tail are inside
    (and, under the body rule, no wall crosses the body)."""
    x0, y0, x1, y1 = chamber.bounding_box
    if model.particle == "point":  # uniform position inside, uniform heading; length 0
        for _ in range(max_tries):
            pos = np.array([rng.uniform(x0, x1), rng.uniform(y0, y1)])
            th = rng.uniform(-np.pi, np.pi)
            if chamber.contains(pos[None], tol=0.0)[0]:
                return np.array([pos[0], pos[1], th, 0.0])
        raise ValueError(f"chamber {chamber.name!r}: no point inside found in {max_tries} uniform tries")
    half = 0.5 * model.l_r
    for _ in range(max_tries):
        cx = rng.uniform(x0, x1)
        cy = rng.uniform(y0, y1)
        th = rng.uniform(-np.pi, np.pi)
        e = np.array([np.cos(th), np.sin(th)])
        ends = np.array([[cx, cy] + half * e, [cx, cy] - half * e])
        if np.all(chamber.contains(ends, tol=0.0)) and not _body_out(chamber, model, ends):
            return np.array([cx, cy, th, model.l_r])
    raise ValueError(
        f"l_r: got {model.l_r!r} mm, a rod of this length cannot be placed in chamber {chamber.name!r} "
        f"(no placement with both ends inside in {max_tries} uniform tries)"
    )


#: How a run's rods may start (an experiment's ``start``): uniform (default, random_initial_state),
#: or at a corner's vertex (vertex_state)
STARTS = ("uniform", "vertex")


def vertex_state(chamber: Chamber, model: RodModel, corner: int = 0, inset: float = 1e-6) -> np.ndarray:
    """A rod (or point) with its head at concave corner ``corner``'s vertex, on the corner's bisector
    pointing into the vertex, ``inset`` mm inside; length l_r (0 for a point).  The start of the
    trapping-from-the-vertex runs (target corner_angle: with D_t = 0, does the rod ever leave?)."""
    if len(chamber.corners) == 0:
        raise ValueError(f"start: 'vertex' needs a chamber with a concave corner; {chamber.name!r} has none")
    k = int(chamber.corners[corner])
    n = len(chamber.vertices)
    v = chamber.vertices[k]
    a = chamber.vertices[(k - 1) % n] - v
    b = chamber.vertices[(k + 1) % n] - v
    bis = a / np.linalg.norm(a) + b / np.linalg.norm(b)  # into the chamber along the bisector
    bis /= np.linalg.norm(bis)
    th = math.atan2(-bis[1], -bis[0])  # the rod points at the vertex
    length = 0.0 if model.particle == "point" else model.l_r
    head = v + inset * bis
    centre = head + 0.5 * length * bis
    return check_initial(chamber, model, [centre[0], centre[1], th, length])


def start_states(chamber: Chamber, model: RodModel, start: str | None, lanes: int) -> np.ndarray | None:
    """The (lanes, 4) start states of ``start`` (STARTS); None for "uniform" (drawn by simulate_lanes)."""
    if start in (None, "uniform"):
        return None
    if start == "vertex":
        return np.tile(vertex_state(chamber, model), (lanes, 1))
    raise ValueError(f"start: got {start!r}, allowed: {STARTS}")


def check_initial(chamber: Chamber, model: RodModel, initial) -> np.ndarray:
    state = np.array(initial, dtype=float).copy()
    if state.shape != (4,) or not np.all(np.isfinite(state)):
        raise ValueError(f"initial: got {initial!r}, allowed: finite [x, y, theta, l]")
    if model.particle == "point":
        if state[3] != 0.0:
            raise ValueError(f"initial: got length {state[3]!r} mm, allowed: 0 for a point particle")
        if not chamber.contains(state[None, :2])[0]:
            raise ValueError(
                f"initial: got {initial!r}, allowed: a point inside chamber {chamber.name!r} (or on its wall)"
            )
        return state
    lo, hi = model.bounds
    if not lo <= state[3] <= hi:
        raise ValueError(f"initial: length {state[3]!r} mm outside [l_min, l_max] = [{lo}, {hi}] mm")
    e = np.array([np.cos(state[2]), np.sin(state[2])])
    ends = np.array([state[:2] + 0.5 * state[3] * e, state[:2] - 0.5 * state[3] * e])
    if not np.all(chamber.contains(ends)):
        raise ValueError(f"initial: got {initial!r}, allowed: a rod with head and tail inside chamber {chamber.name!r}")
    if _body_out(chamber, model, ends):
        raise ValueError(
            f"initial: got {initial!r}, allowed: a rod whose body no wall of chamber {chamber.name!r} crosses "
            "(body_rule)"
        )
    return state


def _body_out(chamber: Chamber, model: RodModel, ends: np.ndarray) -> bool:
    """A wall crosses the body of the rod with these ends [head, tail], under the body rule."""
    if model.body_rule == "none" or chamber.convex:
        return False
    (hx, hy), (tx, ty) = ends
    return bool(body_crosses(float(tx), float(ty), float(hx), float(hy), np.int64(chamber.kind), chamber.walls))
