"""The wall primitives: arithmetic on a chamber's arrays, shared by :mod:`replicate.geometry`
(``Chamber``) and the kernels of :mod:`replicate.dynamics`.

A chamber reaches the kernels as data only (``Chamber.walls``, ``kind``, ``radius``, ``convex``;
conventions in :mod:`replicate.geometry`): ``walls`` holds one row per wall k,
``[x0, y0, x1, y1, n_x, n_y, c, ...]``, wall k from vertex k to vertex k+1 with outward normal n
and n.p = c on its line.  Every function here is numba-jitted and does arithmetic only.

The shape's kind is switched on here only, once in each of the primitives the kernels call
(section "The kernels' primitives"): what lies beyond the boundary and where its nearest point is
(``outside_distance``, ``outside_and_nearest``, ``nearest_boundary_point``, and the fast route's
``beyond_excess``, ``beyond_nearest``, ``settled``), the rod's inside test of a convex chamber
(``rod_excess``), the outward normal and the literal wall rule's target (``outward_normal``,
``zero_normal_target``), the body rule's tests (``body_crosses``, ``body_clearance``), and whether
the boundary is its straight walls alone (``walls_only``: the lane kernel's wall-by-wall loops).
A new shape is one more branch in each of them; the kernel files do not name kinds.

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


#: a nearest boundary point closer than this (as a fraction of the wall) to a wall's end is its vertex
VERTEX_FRACTION = 1e-9


@njit(cache=True)
def _wall_holding(qx, qy, walls):
    """The wall nearest the boundary point q (the first of equals) and q's position along it (0..1)."""
    best = 1e300
    kb = 0
    tb = 0.0
    for k in range(walls.shape[0]):
        t = min(1.0, max(0.0, foot(qx, qy, walls, k)))
        fx = walls[k, 0] + t * (walls[k, 2] - walls[k, 0])
        fy = walls[k, 1] + t * (walls[k, 3] - walls[k, 1])
        d = (qx - fx) ** 2 + (qy - fy) ** 2
        if d < best:
            best = d
            kb = k
            tb = t
    return kb, tb


@njit(cache=True)
def _outward_normal(hx, hy, qx, qy, kind, walls, radius):
    """Outward normal of the boundary at its point q nearest the escaped head h: the circle's radial
    direction, a wall's normal, or at a vertex the direction from the vertex to the head (taken
    from the geometry, not from h - q, which is ill-conditioned for a head just beyond a wall)."""
    if kind == KIND_CIRCLE:
        return qx / radius, qy / radius
    kb, tb = _wall_holding(qx, qy, walls)
    if VERTEX_FRACTION < tb < 1.0 - VERTEX_FRACTION:
        return walls[kb, 4], walls[kb, 5]
    nx = hx - qx
    ny = hy - qy
    nn = math.sqrt(nx * nx + ny * ny)
    if nn <= 0.0:
        return walls[kb, 4], walls[kb, 5]
    return nx / nn, ny / nn


@njit(cache=True)
def _per_wall_target(h0x, h0y, hx, hy, qx, qy, walls):
    """The literal rule with ``corner_normal="per_wall"`` (:mod:`replicate.dynamics`, "Corner normal"): the head's
    proposed motion d = h - h0 projected onto the cone {d . n_k <= 0} of the walls k it would cross.

    The walls it would cross: the wall holding q, the boundary point nearest the proposed head, and
    its two neighbours, those of them whose line the head h lies beyond (more than ON_WALL_TOL).  On a
    wall's interior that is the one wall (the vertex reading's normal); at a concave corner both walls.
    The projection is simultaneous (the Euclidean projection onto the intersection of the half-planes,
    the chamber's tangent cone there), not sequential: one wall's component removed after the other's
    could re-create the first where the walls are not perpendicular.  In 2D it is the single-wall
    removal that satisfies every wall, the smallest if several do, else the cone's apex (the head
    stays where it was).  At a reflex vertex (a convex corner of the chamber: the L-shape's notch) the
    chamber is the union of the two half-planes, and the projection onto the union removes one wall's
    component only, the smaller.  Falls back to q if the motion has no outward part."""
    n = walls.shape[0]
    kb, _ = _wall_holding(qx, qy, walls)
    dx = hx - h0x
    dy = hy - h0y
    # the candidate walls (kb - 1, kb, kb + 1) and d's outward component on each the head is beyond
    act0 = False
    act1 = False
    act2 = False
    c0 = 0.0
    c1 = 0.0
    c2 = 0.0
    k0 = (kb + n - 1) % n
    k2 = (kb + 1) % n
    if walls[k0, 4] * hx + walls[k0, 5] * hy - walls[k0, 6] > ON_WALL_TOL and k0 != kb:
        c0 = dx * walls[k0, 4] + dy * walls[k0, 5]
        act0 = True
    if walls[kb, 4] * hx + walls[kb, 5] * hy - walls[kb, 6] > ON_WALL_TOL:
        c1 = dx * walls[kb, 4] + dy * walls[kb, 5]
        act1 = True
    if walls[k2, 4] * hx + walls[k2, 5] * hy - walls[k2, 6] > ON_WALL_TOL and k2 != kb and k2 != k0:
        c2 = dx * walls[k2, 4] + dy * walls[k2, 5]
        act2 = True
    # a reflex joint among the active walls: the union's projection, one component only
    if act1 and (act0 or act2):
        for side in range(2):
            if side == 0 and not act0:
                continue
            if side == 1 and not act2:
                continue
            j = k0 if side == 0 else kb  # the wall ending at the joint
            k = kb if side == 0 else k2  # the wall starting there
            cross = (walls[j, 2] - walls[j, 0]) * (walls[k, 3] - walls[k, 1]) - (walls[j, 3] - walls[j, 1]) * (
                walls[k, 2] - walls[k, 0]
            )
            if cross < 0.0:  # a right turn of the counter-clockwise boundary: a reflex vertex
                ca = c0 if side == 0 else c1
                cb = c1 if side == 0 else c2
                if ca <= 0.0 and cb <= 0.0:
                    return qx, qy
                if ca > 0.0 and (cb <= 0.0 or ca <= cb):
                    return hx - ca * walls[j, 4], hy - ca * walls[j, 5]
                return hx - cb * walls[k, 4], hy - cb * walls[k, 5]
    if not ((act0 and c0 > 0.0) or (act1 and c1 > 0.0) or (act2 and c2 > 0.0)):
        return qx, qy
    # convex cone: the smallest single-wall removal that leaves no active wall's component outward
    bestr = 1e300
    rx = dx  # none works: the apex, the whole motion removed
    ry = dy
    for i in range(3):
        if i == 0:
            ok, ci, k = act0, c0, k0
        elif i == 1:
            ok, ci, k = act1, c1, kb
        else:
            ok, ci, k = act2, c2, k2
        if not ok or ci <= 0.0:
            continue
        ex = dx - ci * walls[k, 4]
        ey = dy - ci * walls[k, 5]
        feasible = True
        if act0 and k != k0 and ex * walls[k0, 4] + ey * walls[k0, 5] > 0.0:
            feasible = False
        if act1 and k != kb and ex * walls[kb, 4] + ey * walls[kb, 5] > 0.0:
            feasible = False
        if act2 and k != k2 and ex * walls[k2, 4] + ey * walls[k2, 5] > 0.0:
            feasible = False
        if feasible and ci < bestr:
            bestr = ci
            rx = ci * walls[k, 4]
            ry = ci * walls[k, 5]
    return hx - rx, hy - ry


@njit(cache=True)
def zero_normal_target(h0x, h0y, hx, hy, qx, qy, kind, walls, radius, per_wall):
    """Where the head goes under the literal rule: its proposed motion h0 -> h with the component along
    the boundary's outward normal removed, so the head keeps its gap to the wall instead of landing on
    it.  A flat wall: the component along its normal (at a vertex :func:`_outward_normal`'s one
    direction, or with ``per_wall`` :func:`_per_wall_target`).  The circle: the radial component, the
    head keeps its distance from the centre (h scaled back to |h0|); removing the component along
    the fixed normal at q instead moves the head a second-order distance off the curved wall each
    step, which shifted the noise-free fixed point by 6e-5 rad at R = 12 mm, dt = 0.005 s.
    Falls back to q if the motion has no outward part."""
    if kind == KIND_CIRCLE:
        r = math.sqrt(hx * hx + hy * hy)
        r0 = math.sqrt(h0x * h0x + h0y * h0y)
        if r <= r0:
            return qx, qy
        f = r0 / r
        return hx * f, hy * f
    if per_wall:
        return _per_wall_target(h0x, h0y, hx, hy, qx, qy, walls)
    nx, ny = _outward_normal(hx, hy, qx, qy, kind, walls, radius)
    dn = (hx - h0x) * nx + (hy - h0y) * ny
    if dn <= 0.0:
        return qx, qy
    return hx - dn * nx, hy - dn * ny


# ---------------------------------------------------------------------- the kernels' primitives
@njit(cache=True, inline="always")
def walls_only(kind):
    """Whether the boundary is its straight walls alone (a polygon): then a point is inside a convex
    chamber exactly when it is inside every wall's half plane, and the lane kernel may loop over the
    walls (its vectorised inside test of a convex polygon)."""
    return kind == KIND_POLYGON


@njit(cache=True, inline="always")
def beyond_excess(px, py, kind, walls, radius, nw):
    """A convex chamber's cheap measure of how far p lies beyond its boundary, and the wall k it is
    beyond: the circle |p| - R (k = 0); a polygon max_k (n_k.p - c_k) over walls 0..nw-1
    (:func:`most_violated_of`; a literal nw from the caller unrolls the loop)."""
    if kind == KIND_CIRCLE:
        return np.sqrt(px * px + py * py) - radius, 0
    return most_violated_of(px, py, walls, nw)


@njit(cache=True, inline="always")
def beyond_nearest(px, py, k, kind, walls, radius):
    """The nearest boundary point of a point p beyond a convex chamber's boundary, k its wall from
    :func:`beyond_excess`: on the circle R p/|p|; on a polygon the foot of the perpendicular on wall
    k if it lies on that wall (see :func:`outside_distance`), else (p beyond a vertex) the nearest
    point of all walls', as :func:`outside_and_nearest` finds it."""
    if kind == KIND_CIRCLE:
        r = np.sqrt(px * px + py * py)
        return radius * px / r, radius * py / r
    t = foot(px, py, walls, k)
    if t >= 0.0 and t <= 1.0:
        return walls[k, 0] + t * (walls[k, 2] - walls[k, 0]), walls[k, 1] + t * (walls[k, 3] - walls[k, 1])
    return nearest_branch_free(px, py, walls)


@njit(cache=True, inline="always")
def settled(hx, hy, tx, ty, kind, walls, radius, nw):
    """A convex chamber after one head-rule correction: the head on the wall (within ON_WALL_TOL) or
    inside, and the tail inside.  Circle: by |h| - R and |t| - R; polygon: the head inside every
    wall's half plane, or within ON_WALL_TOL beyond its most violated wall with its foot on that wall,
    and the tail inside every wall's half plane (walls 0..nw-1, as :func:`beyond_excess`)."""
    if kind == KIND_CIRCLE:
        return np.sqrt(hx * hx + hy * hy) - radius <= ON_WALL_TOL and np.sqrt(tx * tx + ty * ty) - radius <= 0.0
    m2, k2 = most_violated_of(hx, hy, walls, nw)
    t2 = foot(hx, hy, walls, k2)
    mt, _ = most_violated_of(tx, ty, walls, nw)
    return (m2 <= 0.0 or (m2 <= ON_WALL_TOL and t2 >= 0.0 and t2 <= 1.0)) and mt <= 0.0


@njit(cache=True, inline="always")
def curved_rod_excess(ax, ay, c, s, hl, kind, radius):
    """:func:`rod_excess` in a curved convex chamber (``walls_only(kind)`` false).  The circle, the
    one such shape: |a|^2 + hl^2 + 2 hl |a.e| - R^2.  Branch-free while it is the only one, so the
    kernel's lane-by-lane loop over it vectorises (a kind branch with the polygon's wall loop inside it
    did not: the circle's step took ~5 % longer, docs/performance.md); a new curved shape adds its
    branch here."""
    return ax * ax + ay * ay + hl * hl + 2.0 * hl * abs(ax * c + ay * s) - radius * radius


@njit(cache=True, inline="always")
def polygon_rod_excess(ax, ay, c, s, hl, walls, nw):
    """:func:`rod_excess` in a convex polygon (``walls_only(kind)``): the max over walls 0..nw-1 of the
    farther end's excess, for wall k n.(a +- hl e) - c = (n.a - c) +- hl (n.e), the larger
    n.a - c + hl |n.e|.  Branch-free, so that the kernel's lane-by-lane loop over the square (nw a
    literal 4) vectorises: through a kind branch the square's step took 57.6-57.9 ns against 50.4-52.5
    (docs/performance.md)."""
    m = -1e300
    for k in range(nw):
        nx = walls[k, 4]
        ny = walls[k, 5]
        v = nx * ax + ny * ay - walls[k, 6] + abs(nx * c + ny * s) * hl
        m = v if v > m else m
    return m


@njit(cache=True, inline="always")
def rod_excess(ax, ay, c, s, hl, kind, walls, radius, nw):
    """The inside test of a rod in a convex chamber (centre a, axis (c, s), half length hl): <= 0
    when both ends are inside (then so is its body): :func:`polygon_rod_excess` or
    :func:`curved_rod_excess` by the shape."""
    if not walls_only(kind):
        return curved_rod_excess(ax, ay, c, s, hl, kind, radius)
    return polygon_rod_excess(ax, ay, c, s, hl, walls, nw)


@njit(cache=True)
def body_crosses(tx, ty, hx, hy, kind, walls):
    """The body rule's test (:func:`body_crosses_wall`): a wall crosses the rod's open body t-h.
    Never in a circle."""
    if kind == KIND_CIRCLE:
        return False
    return body_crosses_wall(tx, ty, hx, hy, walls)


@njit(cache=True)
def body_clearance(tx, ty, hx, hy, kind, walls):
    """The body's clearance from the boundary's convex corners (:func:`reflex_clearance`); 1e300 in
    a circle (none)."""
    if kind == KIND_CIRCLE:
        return 1e300
    return reflex_clearance(tx, ty, hx, hy, walls)
