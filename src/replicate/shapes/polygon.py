"""The polygon's Python side: what a :class:`replicate.geometry.Chamber` of kind KIND_POLYGON
answers differently from a circle (its kernel side: the polygon arithmetic of :mod:`replicate.walls`),
its fields from the vertices, and the config shapes built from vertices (square, lshape, polygon).

Conventions (:mod:`replicate.geometry`): CCW vertices, vertex 0 bottom-left, wall k from vertex k to
vertex k+1.  Every function but the builders takes the chamber.  Units: mm, rad.
"""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from ..walls import KIND_POLYGON

KIND = KIND_POLYGON

#: a vertex is a (trapping) corner when the wall turns there by at least this much (rad): a 179.994-degree
#: vertex in the middle of a wall is a straight wall, not a corner; choice: 1 degree (the paper's
#: corners turn by 90 degrees, the corner-angle study's by 30 or more)
MIN_CORNER_TURN_RAD = math.radians(1.0)
#: largest vertex coordinate accepted (mm): 1 km, far beyond any chamber, far below overflow
MAX_COORD_MM = 1e6


def fields(vertices, name: str = "polygon") -> dict:
    """The Chamber's fields of a simple polygon from CCW vertices (mm).  Raises ``ValueError`` if not
    simple or not CCW."""
    v = np.asarray(vertices, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3:
        raise ValueError(f"polygon vertices: got shape {v.shape}, need (N, 2) with N >= 3")
    if not np.all(np.isfinite(v)):
        raise ValueError("polygon vertices: all coordinates must be finite")
    if np.abs(v).max() > MAX_COORD_MM:  # 1e200 overflowed the area to NaN, which passed
        raise ValueError(
            f"polygon vertices: got a coordinate of {np.abs(v).max():.3g} mm, allowed: |x|, |y| <= {MAX_COORD_MM:g} mm"
        )
    n = len(v)
    for i in range(n):
        if np.allclose(v[i], v[(i + 1) % n]):
            raise ValueError(
                f"polygon vertices: vertex {i} repeats vertex {(i + 1) % n}; a simple polygon needs distinct vertices"
            )
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue  # neighbours share a vertex
            if _segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]):
                raise ValueError(
                    f"polygon vertices: edges {i} and {j} intersect; the polygon is not simple "
                    "(allowed: a simple polygon, edges meet only at shared vertices)"
                )
    x, y = v[:, 0], v[:, 1]
    area2 = float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
    extent = float(np.ptp(v, axis=0).max())
    if abs(area2) <= 1e-12 * extent**2:  # relative to the polygon's size
        raise ValueError(
            f"polygon vertices: area {area2 / 2:.3g} mm^2 is zero at the scale of the polygon ({extent:.3g} mm): "
            "its vertices lie on one line, allowed: a polygon that encloses an area"
        )
    if area2 <= 0:
        raise ValueError(f"polygon vertices: signed area {area2 / 2:.6g} mm^2 <= 0; vertices must be counter-clockwise")
    key = np.lexsort((v[:, 1], v[:, 0] + v[:, 1]))
    v = np.roll(v, -int(key[0]), axis=0)
    a, b = v, np.roll(v, -1, axis=0)
    d = b - a
    L = np.hypot(d[:, 0], d[:, 1])
    nrm = np.stack([d[:, 1] / L, -d[:, 0] / L], -1)  # outward for CCW
    off = (nrm * a).sum(-1)
    walls = np.ascontiguousarray(np.column_stack([a, b, nrm, off, 1.0 / L**2]))
    # interior angle < pi  <=>  left turn at the vertex (cross of incoming, outgoing > 0)
    din = a - np.roll(a, 1, axis=0)
    cross = din[:, 0] * d[:, 1] - din[:, 1] * d[:, 0]
    turn = cross / (np.hypot(din[:, 0], din[:, 1]) * L)  # sin of the turn at the vertex: relative, not mm^2
    corners = np.flatnonzero(turn > math.sin(MIN_CORNER_TURN_RAD))
    convex = bool(np.all(turn > -1e-12))
    return dict(name=name, kind=KIND_POLYGON, vertices=v, walls=walls, convex=convex, corners=corners)




def square_fields(side: float, name: str | None = None) -> dict:
    """The fields of the square [0, side]^2."""
    if not side > 0:
        raise ValueError(f"square side: got {side!r}, need a positive length in mm")
    s = float(side)
    return fields([(0, 0), (s, 0), (s, s), (0, s)], name=name or f"square{s:g}")


def l_shape_fields(long_side: float, name: str | None = None) -> dict:
    """The fields of the L-shape with long sides ``long_side``, its notch of half that size
    (:func:`replicate.geometry.l_shape`)."""
    a = float(long_side)
    h = a / 2
    return fields([(0, 0), (a, 0), (a, h), (h, h), (h, a), (0, a)], name=name or f"lshape{a:g}")


#: config shapes (``chambers.*.shape``) built here: spec, name -> the Chamber's fields
#: what each config shape of this module needs in its chamber spec: key, what is allowed
SPEC_NEEDS = {
    "square": ("size_mm", "a positive length (mm)"),
    "lshape": ("size_mm", "a positive length (mm)"),
    "polygon": ("vertices", "a list of [x, y] vertices (mm)"),
}
SPECS = {
    "square": lambda spec, name: square_fields(spec["size_mm"], name),
    "lshape": lambda spec, name: l_shape_fields(spec["size_mm"], name),
    "polygon": lambda spec, name: fields(spec["vertices"], name or "polygon"),
}


def perimeter(ch) -> float:
    return float(np.hypot(ch.walls[:, 2] - ch.walls[:, 0], ch.walls[:, 3] - ch.walls[:, 1]).sum())


def area(ch) -> float:
    x, y = ch.vertices[:, 0], ch.vertices[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def bounding_box(ch) -> tuple[float, float, float, float]:
    lo, hi = ch.vertices.min(axis=0), ch.vertices.max(axis=0)
    return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))


def corner_points(ch) -> np.ndarray:
    return ch.vertices[ch.corners]


def reflex(ch) -> np.ndarray:
    d = ch.walls[:, 2:4] - ch.walls[:, 0:2]
    din = np.roll(d, 1, axis=0)
    return np.flatnonzero(din[:, 0] * d[:, 1] - din[:, 1] * d[:, 0] < -1e-12)


def signed_distance(ch, p: np.ndarray) -> np.ndarray:
    _, d, _ = ch.nearest_segment(p)
    return np.where(ch.contains(p, tol=0.0), -d, d)


def contains(ch, p: np.ndarray, tol: float) -> np.ndarray:
    x, y = p[..., 0], p[..., 1]
    inside = np.zeros(x.shape, dtype=bool)
    v = ch.vertices
    for i in range(len(v)):  # crossing number
        x0, y0 = v[i]
        x1, y1 = v[(i + 1) % len(v)]
        with np.errstate(divide="ignore", invalid="ignore"):
            cond = (y0 > y) != (y1 > y)
            xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
        inside ^= cond & (x < xc)
    if tol > 0:
        _, d, _ = ch.nearest_segment(p)
        inside |= d <= tol
    return inside


def wall_nearest(ch, p: np.ndarray):
    """The nearest wall of each point (:meth:`Chamber.nearest_segment`), which the analysis asks once
    for its three queries."""
    return ch.nearest_segment(p)


def nearest_wall(ch, p: np.ndarray, nearest=None):
    k, d, _ = ch.nearest_segment(p) if nearest is None else nearest
    return k, d, ch.walls[k][..., 4:6]


def perimeter_coordinate(ch, p: np.ndarray, nearest=None) -> np.ndarray:
    k, _, q = ch.nearest_segment(p) if nearest is None else nearest
    w = ch.walls
    seglen = np.hypot(w[:, 2] - w[:, 0], w[:, 3] - w[:, 1])
    start = np.concatenate([[0.0], np.cumsum(seglen)[:-1]])
    return start[k] + np.hypot(q[..., 0] - w[k, 0], q[..., 1] - w[k, 1])


def side_mm(ch) -> float:
    """The length the analysis files record as the chamber's size: the mean wall length."""
    return ch.perimeter / max(1, len(ch.walls))


def _wall_distance(v: np.ndarray, p: np.ndarray) -> float:
    """Distance (mm) from the point ``p`` to the nearest of the closed polygon ``v``'s edges."""
    a, b = v, np.roll(v, -1, axis=0)
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    return float(np.min(np.hypot(*(a + t[:, None] * ab - p).T)))


def fit_disc(ch) -> tuple[float, np.ndarray, float]:
    """(longest chord: the longest vertex distance, the vertices' mean, the radius of the disc about
    it clear of every wall, 0 if the mean lies outside)."""
    v = ch.vertices
    longest = np.max(np.hypot(*(v[:, None, :] - v[None, :, :]).transpose(2, 0, 1)))
    centre = v.mean(axis=0)
    r = _wall_distance(v, centre) if ch.contains(centre[None], tol=0.0)[0] else 0.0
    return longest, centre, r


def interior_angles(chamber) -> np.ndarray:
    """Interior angle (rad) at each vertex of a polygon chamber (CCW)."""
    v = chamber.vertices
    a = np.roll(v, 1, axis=0) - v
    b = np.roll(v, -1, axis=0) - v
    turn = np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], (a * b).sum(1))  # angle from b to a, CCW positive
    return np.mod(-turn, 2.0 * np.pi)


def exact_region_areas(ch, d_c: float) -> np.ndarray | None:
    """Exact (centre, boundary, corner) areas where they have a closed form, else None.

    Rectangle with a
    corner region at each 90-degree vertex, d_c at most half the shortest side: each corner is a
    quarter disc (pi d_c^2 / 4); each side's strip of width d_b = d_c / sqrt(2) loses at each end
    its overlap with the quarter disc, int_0^d_b sqrt(d_c^2 - y^2) dy = d_b sqrt(d_c^2 - d_b^2) / 2
    + d_c^2 asin(d_b / d_c) / 2 (the d_b x d_b square where two strips meet lies inside the disc).
    """
    d_b = d_c / np.sqrt(2.0)
    v = ch.vertices
    if len(v) != 4 or len(ch.corners) != 4:
        return convex_region_areas(ch, d_c)
    e = np.roll(v, -1, axis=0) - v
    sides = np.hypot(e[:, 0], e[:, 1])
    if np.max(np.abs((e * np.roll(e, -1, axis=0)).sum(1))) > 1e-9 * sides.max() ** 2 or d_c > 0.5 * sides.min():
        return None
    ends = d_b * np.sqrt(d_c**2 - d_b**2) / 2 + d_c**2 * np.arcsin(d_b / d_c) / 2
    corner = 4 * np.pi * d_c**2 / 4
    boundary = d_b * sides.sum() - 8 * ends
    return np.array([ch.area - corner - boundary, boundary, corner])


def convex_region_areas(ch, d_c: float) -> np.ndarray | None:
    """Exact (centre, boundary, corner) areas of a convex polygon whose corner discs see only their
    own two walls; None otherwise (then counted on the grid).

    With d_b = d_c / sqrt 2, interior angles alpha_i, perimeter P and area A:

    * corner i: the sector alpha_i d_c^2 / 2 (the disc of radius d_c about vertex i inside the
      polygon, when no other wall comes within d_c + d_b of the vertex and discs do not meet);
    * the strip within d_b of the boundary: A - A_in, with the inner parallel polygon's area
      A_in = A - P d_b + d_b^2 sum_i cot(alpha_i / 2) (every side keeps a positive length);
    * the part of sector i farther than d_b from both walls: points at angle phi from the
      bisector and distance r from the vertex are d_b from the walls at r = d_b / sin(alpha/2 - |phi|),
      so it is int (d_c^2 - d_b^2 / sin^2(alpha/2 - |phi|)) dphi over |phi| < phi_m =
      alpha/2 - asin(d_b/d_c): d_c^2 phi_m - d_b^2 (cot u_0 - cot(alpha/2)), u_0 = asin(d_b/d_c)
      (zero when phi_m <= 0, e.g. the square: its quarter discs lie inside the strip);

    so corner = sum of sectors, centre = A_in - sum of those inner parts, boundary = the rest.
    For a rectangle it equals the closed form above (tests/test_geometry.py).
    """
    if not ch.convex or len(ch.corners) != len(ch.vertices):
        return None
    d_b = d_c / np.sqrt(2.0)
    v = ch.vertices
    n = len(v)
    alpha = interior_angles(ch)
    sides = np.hypot(*(np.roll(v, -1, 0) - v).T)
    half_cot = 1.0 / np.tan(alpha / 2)
    # the inner parallel polygon keeps every side; no two corner discs meet
    if np.any(sides - d_b * (half_cot + np.roll(half_cot, -1)) <= 0) or np.any(sides < 2 * d_c):
        return None
    for i in range(n):  # no other wall within d_c + d_b of a vertex
        for k in range(n):
            if k in (i, (i - 1) % n):
                continue
            w = ch.walls[k]
            if w[4] * v[i, 0] + w[5] * v[i, 1] - w[6] > -(d_c + d_b):
                return None
    corner = float(np.sum(alpha) * d_c**2 / 2)
    inner = ch.area - ch.perimeter * d_b + d_b**2 * float(np.sum(half_cot))
    u0 = np.arcsin(d_b / d_c)
    phi_m = alpha / 2 - u0
    deep = np.where(phi_m > 0, d_c**2 * phi_m - d_b**2 * (1 / np.tan(u0) - half_cot), 0.0)
    centre = inner - float(np.sum(deep))
    return np.array([centre, ch.area - centre - corner, corner])


def convex_cover(ch) -> np.ndarray:
    """:attr:`Chamber.convex_cover` of a polygon (the Chamber keeps one per geometry)."""
    none = np.zeros((0, 0, 3))
    if ch.convex or len(reflex(ch)) != 1:
        return none
    v = ch.vertices
    n = len(v)
    j = int(reflex(ch)[0])
    r = v[j]
    pieces = []
    for d in (
        r - v[(j - 1) % n],
        r - v[(j + 1) % n],
    ):  # the wall ending at r, the wall starting there, extended beyond r
        d = d / np.hypot(*d)
        best, hit = np.inf, None
        for k in range(n):
            if k in ((j - 1) % n, j):
                continue
            a, b = v[k], v[(k + 1) % n]
            e = b - a
            den = d[0] * e[1] - d[1] * e[0]
            if abs(den) < 1e-12:
                continue
            w = a - r
            t = (w[0] * e[1] - w[1] * e[0]) / den  # along the ray
            u = (w[0] * d[1] - w[1] * d[0]) / den  # along the wall
            if t > 1e-9 and -1e-12 <= u <= 1 + 1e-12 and t < best:
                best, hit = t, (k, r + t * d)
        if hit is None:
            return none
        k, a = hit
        # CCW: from the hit point a along the walls to r, and from r along the walls back to a
        one = [a] + [v[(k + 1 + i) % n] for i in range((j - k - 1) % n + 1)]
        two = [v[(j + i) % n] for i in range((k - j) % n + 1)] + [a]
        for pts in (one, two):
            pts = [q for i, q in enumerate(pts) if np.hypot(*(q - pts[i - 1])) > 1e-9]
            try:
                piece = SimpleNamespace(**fields(pts))
            except ValueError:  # a degenerate piece (the cut along a wall): no cover, the general test alone
                return none
            if not piece.convex:
                return none
            pieces.append(piece)
    def inside(p, q):  # every vertex of p inside q
        return all((q.walls[:, 4] * x + q.walls[:, 5] * y - q.walls[:, 6] <= 1e-9).all() for x, y in p.vertices)

    keep = [
        p
        for i, p in enumerate(pieces)
        if not any(inside(p, q) and (not inside(q, p) or m < i) for m, q in enumerate(pieces) if m != i)
    ]
    halfplanes = []
    for p in keep:  # each line once (r, a vertex on a straight edge of its piece, gives a line twice)
        rows = []
        for row in p.walls[:, 4:7]:
            if not any(np.allclose(row, q, rtol=0.0, atol=1e-12) for q in rows):
                rows.append(row)
        halfplanes.append(rows)
    out = np.zeros((len(keep), max(len(h) for h in halfplanes), 3))
    out[:, :, 2] = 1e300
    for i, rows in enumerate(halfplanes):
        out[i, : len(rows)] = rows
    return out


def _segments_intersect(p1, p2, q1, q2) -> bool:
    """Proper or touching intersection of closed segments p1p2 and q1q2."""

    def orient(a, b, c):
        v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        return 0 if abs(v) < 1e-12 else (1 if v > 0 else -1)

    def on_seg(a, b, c):
        return min(a[0], b[0]) - 1e-12 <= c[0] <= max(a[0], b[0]) + 1e-12 and min(
            a[1], b[1]
        ) - 1e-12 <= c[1] <= max(a[1], b[1]) + 1e-12

    o1, o2 = orient(p1, p2, q1), orient(p1, p2, q2)
    o3, o4 = orient(q1, q2, p1), orient(q1, q2, p2)
    if o1 != o2 and o3 != o4:
        return True
    return (
        (o1 == 0 and on_seg(p1, p2, q1))
        or (o2 == 0 and on_seg(p1, p2, q2))
        or (o3 == 0 and on_seg(q1, q2, p1))
        or (o4 == 0 and on_seg(q1, q2, p2))
    )
