"""The wall primitives: arithmetic on a chamber's arrays, shared by :mod:`replicate.geometry`
(``Chamber``) and the kernels of :mod:`replicate.dynamics`.

A chamber reaches the kernels as data only (``Chamber.walls``, ``kind``, ``radius``, ``convex``;
conventions in :mod:`replicate.geometry`): ``walls`` holds one row per wall k,
``[x0, y0, x1, y1, n_x, n_y, c, ...]``, wall k from vertex k to vertex k+1 with outward normal n
and n.p = c on its line.  Every function here is numba-jitted and does arithmetic only.

Units: mm, rad.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

KIND_POLYGON = 0
KIND_CIRCLE = 1

#: Points this close outside a wall (mm) count as on the wall (round-off only).
ON_WALL_TOL = 1e-12


# ---------------------------------------------------------------------- numba kernels
@njit(cache=True)
def crossing_inside(px, py, walls):
    """Point in polygon by the crossing number (any simple polygon)."""
    inside = False
    for k in range(walls.shape[0]):
        x0 = walls[k, 0]
        y0 = walls[k, 1]
        x1 = walls[k, 2]
        y1 = walls[k, 3]
        if (y0 > py) != (y1 > py):
            xc = x0 + (py - y0) * (x1 - x0) / (y1 - y0)
            if px < xc:
                inside = not inside
    return inside


@njit(cache=True, inline="always")
def most_violated(px, py, walls):
    """max_k (n_k.p - c_k) and its wall k (the first of equal ones)."""
    return most_violated_of(px, py, walls, walls.shape[0])


@njit(cache=True, inline="always")
def most_violated_of(px, py, walls, n):
    """``most_violated`` over walls 0..n-1, n = walls.shape[0]: where the caller passes a literal n
    (the kernel's square, n = 4), LLVM unrolls the loop, which speeds up the kernel's fast head-rule
    route (measured: docs/performance.md, "Measured costs behind design choices")."""
    m = -1e300
    kb = 0
    for k in range(n):
        v = walls[k, 4] * px + walls[k, 5] * py - walls[k, 6]
        kb = k if v > m else kb
        m = v if v > m else m
    return m, kb


@njit(cache=True, inline="always")
def foot(px, py, walls, k):
    """Parameter t of the foot of the perpendicular from p on wall k's line (t in [0, 1] on the wall)."""
    ax = walls[k, 0]
    ay = walls[k, 1]
    return ((px - ax) * (walls[k, 2] - ax) + (py - ay) * (walls[k, 3] - ay)) * walls[k, 7]


@njit(cache=True)
def nearest_segments(x, y, walls):
    """For each point (x[j], y[j]): the nearest wall k, the distance to it and the nearest point on it.

    Walls (K, 4) as (ax, ay, bx, by); the first of equally near walls.  The arithmetic of the NumPy
    loop it replaced in :meth:`Chamber.nearest_segment`: t = ((p - a).(b - a)) / |b - a|^2
    clipped to [0, 1], q = a + t (b - a), d = hypot(p - q).  Not :func:`nearest_branch_free`,
    whose shape it shares: that is the kernel's arithmetic (times the stored 1/|b - a|^2,
    squared distances compared), and each keeps the numbers of the code it stands for.
    """
    n = x.shape[0]
    kk = np.zeros(n, dtype=np.int64)
    best = np.full(n, np.inf)
    q = np.zeros((n, 2))
    for j in range(n):
        px = x[j]
        py = y[j]
        bd = np.inf
        bk = 0
        bx = 0.0
        by = 0.0
        for i in range(walls.shape[0]):
            ax = walls[i, 0]
            ay = walls[i, 1]
            dx = walls[i, 2] - ax
            dy = walls[i, 3] - ay
            t = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)
            t = min(max(t, 0.0), 1.0)
            cx = ax + t * dx
            cy = ay + t * dy
            d = math.hypot(px - cx, py - cy)
            if d < bd:
                bd = d
                bk = i
                bx = cx
                by = cy
        kk[j] = bk
        best[j] = bd
        q[j, 0] = bx
        q[j, 1] = by
    return kk, best, q


@njit(cache=True)
def nearest_branch_free(px, py, walls):
    """Nearest point of a polygon's boundary: every wall, selects instead of branches.

    The arithmetic per wall is that of :func:`nearest_boundary_point` (same result).
    """
    best = 1e300
    bx = 0.0
    by = 0.0
    for k in range(walls.shape[0]):
        ax = walls[k, 0]
        ay = walls[k, 1]
        dx = walls[k, 2] - ax
        dy = walls[k, 3] - ay
        t = ((px - ax) * dx + (py - ay) * dy) * walls[k, 7]
        t = 0.0 if t < 0.0 else t
        t = 1.0 if t > 1.0 else t
        qx = ax + t * dx
        qy = ay + t * dy
        d = (px - qx) ** 2 + (py - qy) ** 2
        closer = d < best
        best = d if closer else best
        bx = qx if closer else bx
        by = qy if closer else by
    return bx, by


@njit(cache=True)
def outside_distance(px, py, kind, walls, radius, convex):
    """How far (mm) the point lies outside the chamber; <= 0 means inside or on the wall.

    For convex polygons inside points return m = max_k (n_k.p - c_k) <= 0 (cheap);
    an outside point whose foot of the perpendicular on the most violated wall k*
    lies on that wall returns m as well (its distance to the polygon is at least m,
    the polygon lying in wall k*'s half plane, and the foot is at distance m); any
    other outside point (beyond a vertex) the distance to its nearest boundary point.
    """
    if kind == KIND_CIRCLE:
        return np.sqrt(px * px + py * py) - radius
    if convex:
        m, kb = most_violated(px, py, walls)
        if m <= 0.0:
            return m
        t = foot(px, py, walls, kb)
        if t >= 0.0 and t <= 1.0:  # the foot on the most violated wall is the nearest point
            return m
        qx, qy = nearest_branch_free(px, py, walls)
        return np.sqrt((px - qx) ** 2 + (py - qy) ** 2)
    m = -1e300
    for k in range(walls.shape[0]):
        v = walls[k, 4] * px + walls[k, 5] * py - walls[k, 6]
        if v > m:
            m = v
    if m <= 0.0:  # inside every wall's half plane => inside
        return m
    inside = crossing_inside(px, py, walls)  # general simple polygon
    qx, qy = nearest_boundary_point(px, py, kind, walls, radius)
    d = np.sqrt((px - qx) ** 2 + (py - qy) ** 2)
    return -d if inside else d


#: the body rule's tolerance (mm): a wall crosses the rod's body when the body's two sides of
#: the wall, and the wall's two ends on either side of the rod's line, are each farther than this
#: from the other line; a rod whose end rests on a wall (within ON_WALL_TOL) does not cross it
BODY_TOL = 1e-9


@njit(cache=True)
def body_crosses_wall(tx, ty, hx, hy, walls):
    """Does a wall cross the rod's body, the open segment from tail t to head h?  (Polygons.)

    A proper crossing of segment t-h with a wall a-b: t and h on strictly opposite sides of the
    wall's line, a and b on strictly opposite sides of the rod's line, each by more than
    BODY_TOL (mm).  With both ends inside a simple polygon this is what a rod whose body passes
    through a wall looks like: for a convex polygon it cannot happen; at a convex vertex of a
    non-convex one (reflex, interior angle > 180 degrees, the notch of the L-shape) the body
    enters the vertex's exterior wedge through one of its walls.  Exact up to BODY_TOL for any
    simple polygon.
    """
    ux = hx - tx
    uy = hy - ty
    ul = np.sqrt(ux * ux + uy * uy)
    if ul <= 0.0:
        return False
    ux /= ul
    uy /= ul
    for k in range(walls.shape[0]):
        et = walls[k, 4] * tx + walls[k, 5] * ty - walls[k, 6]  # signed distances of t, h from the wall's line
        eh = walls[k, 4] * hx + walls[k, 5] * hy - walls[k, 6]
        if not ((et > BODY_TOL and eh < -BODY_TOL) or (et < -BODY_TOL and eh > BODY_TOL)):
            continue
        da = ux * (walls[k, 1] - ty) - uy * (walls[k, 0] - tx)  # signed distances of a, b from the rod's line
        db = ux * (walls[k, 3] - ty) - uy * (walls[k, 2] - tx)
        if (da > BODY_TOL and db < -BODY_TOL) or (da < -BODY_TOL and db > BODY_TOL):
            return True
    return False


@njit(cache=True)
def reflex_clearance(tx, ty, hx, hy, walls):
    """Distance (mm) from the segment t-h to the nearest reflex vertex (interior angle > 180
    degrees) of a CCW polygon; 1e300 if it has none.

    Along a step every point of the rod moves by at most the kernel's bound on its ends' motion,
    and a rod whose ends stay inside can only come to cross a wall by passing a reflex vertex
    first; so the lane kernel takes a step without the body test while this clearance, less the
    motion since it was measured, stays positive.
    """
    best = 1e300
    n = walls.shape[0]
    ux = hx - tx
    uy = hy - ty
    uu = ux * ux + uy * uy
    for k in range(n):
        j = k - 1 if k > 0 else n - 1  # wall j ends where wall k starts: the vertex a_k
        cross = (walls[j, 2] - walls[j, 0]) * (walls[k, 3] - walls[k, 1]) - (walls[j, 3] - walls[j, 1]) * (
            walls[k, 2] - walls[k, 0]
        )
        if cross >= 0.0:  # a left turn (CCW): a convex corner of the interior, not reflex
            continue
        vx = walls[k, 0]
        vy = walls[k, 1]
        s = ((vx - tx) * ux + (vy - ty) * uy) / uu if uu > 0.0 else 0.0
        s = 0.0 if s < 0.0 else (1.0 if s > 1.0 else s)
        d = np.sqrt((tx + s * ux - vx) ** 2 + (ty + s * uy - vy) ** 2)
        best = d if d < best else best
    return best


@njit(cache=True)
def nearest_boundary_point(px, py, kind, walls, radius):
    """Nearest point of the chamber boundary (a wall point or, at a corner, the vertex)."""
    if kind == KIND_CIRCLE:
        r = np.sqrt(px * px + py * py)
        if r == 0.0:
            return radius, 0.0
        return radius * px / r, radius * py / r
    return nearest_branch_free(px, py, walls)


@njit(cache=True)
def outside_and_nearest(px, py, kind, walls, radius, convex):
    """``outside_distance`` and the nearest boundary point in one pass.

    Returns (d, qx, qy) with d exactly what :func:`outside_distance` returns; the
    point q is :func:`nearest_boundary_point` wherever d > 0 (for a point of a
    convex polygon inside every wall's half plane it is not needed and returned as
    (px, py)).  The kernels' head rule needs both for the same point.  Convex
    polygons take a short route (see :func:`outside_distance`); the general search
    near a vertex visits every wall without data-dependent branches.
    """
    if kind == KIND_CIRCLE:
        r = np.sqrt(px * px + py * py)
        if r == 0.0:
            return r - radius, radius, 0.0
        return r - radius, radius * px / r, radius * py / r
    if convex:
        m, kb = most_violated(px, py, walls)
        if m <= 0.0:  # inside every wall's half plane: inside
            return m, px, py
        t = foot(px, py, walls, kb)
        if t >= 0.0 and t <= 1.0:
            # the foot of the perpendicular on the most violated wall lies on that wall: it is
            # the nearest boundary point (the polygon lies in that wall's half plane, so no
            # point of it is nearer than m), and m is the distance
            return m, walls[kb, 0] + t * (walls[kb, 2] - walls[kb, 0]), walls[kb, 1] + t * (walls[kb, 3] - walls[kb, 1])
        qx, qy = nearest_branch_free(px, py, walls)
        return np.sqrt((px - qx) ** 2 + (py - qy) ** 2), qx, qy
    m = -1e300
    for k in range(walls.shape[0]):
        v = walls[k, 4] * px + walls[k, 5] * py - walls[k, 6]
        if v > m:
            m = v
    if m <= 0.0:  # inside every wall's half plane => inside
        return m, px, py
    qx, qy = nearest_boundary_point(px, py, kind, walls, radius)
    d = np.sqrt((px - qx) ** 2 + (py - qy) ** 2)
    return (-d if crossing_inside(px, py, walls) else d), qx, qy
