"""Chambers as data: circle and simple polygons (paper Fig. 1(b-d), Fig. 2(b)).

A chamber is described by arrays, never by its name, so the numba kernels in
:mod:`replicate.dynamics` do not branch on which chamber they run in; they only
branch on the *kind* of boundary (straight walls or a circle).

Conventions (units: mm, rad)
----------------------------
* Polygons are given by their vertices, counter-clockwise (CCW).  The vertex
  list is rotated so that vertex 0 is the *bottom-left* vertex (smallest
  ``x + y``, ties broken by smallest ``y``): the paper measures the perimeter
  coordinate ``s`` "counterclockwise from the bottom-left vertex" (Sec.
  "Boundary aligning dynamics").  Wall ``k`` runs from vertex ``k`` to vertex
  ``k+1``.
* The circle of radius R is centred on the origin; its perimeter coordinate
  starts at the bottom-left point (polar angle 5*pi/4) and runs CCW.  (The paper
  uses ``s`` only for the square; this choice only fixes an origin.)
* Outward normal ``n`` and CCW tangent ``t = rot(+90 deg) n``.
* "Concave corner" is the paper's term for a corner the worm can be trapped in
  (interior angle < pi, e.g. every corner of the square); "convex corner" is a
  reflex vertex (interior angle > pi), around which the worm does not follow
  the wall (Fig. 1(d)).
* Regions (Sec. "Spatial distribution", Fig. 2(b)): *corner* = within ``d_c`` of
  a concave corner; *boundary* = within ``d_b = d_c / sqrt(2)`` of a wall and not
  in a corner region; *centre* = the rest.

The polygon of Fig. 1(d) is not specified beyond "long sides 4 cm, concave and
convex corners"; :func:`l_shape` is our choice (documented in config.yaml).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .walls import KIND_CIRCLE, KIND_POLYGON, ON_WALL_TOL, nearest_segments

REGION_CENTRE = 0
REGION_BOUNDARY = 1
REGION_CORNER = 2
REGION_NAMES = ("centre", "boundary", "corner")
#: a vertex is a (trapping) corner when the wall turns there by at least this much (rad): a 179.994-degree
#: vertex in the middle of a wall is a straight wall, not a corner; choice: 1 degree (the paper's
#: corners turn by 90 degrees, the corner-angle study's by 30 or more)
MIN_CORNER_TURN_RAD = math.radians(1.0)
#: largest vertex coordinate accepted (mm): 1 km, far beyond any chamber, far below overflow
MAX_COORD_MM = 1e6

#: Region areas already computed in this process: (geometry, d_c, resolution) -> areas.
_AREAS: dict = {}


_COVERS: dict = {}


def _one_notch_cover(ch: "Chamber") -> np.ndarray:
    """:attr:`Chamber.convex_cover` (computed once per geometry)."""
    none = np.zeros((0, 0, 3))
    if ch.kind == KIND_CIRCLE or ch.convex or len(ch.reflex) != 1:
        return none
    v = ch.vertices
    n = len(v)
    j = int(ch.reflex[0])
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
                piece = polygon(pts)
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


@dataclass(frozen=True)
class Chamber:
    """A closed chamber.  Build with :func:`polygon`, :func:`square`, :func:`circle`."""

    name: str
    kind: int
    vertices: np.ndarray = field(repr=False)  # (N, 2), CCW, vertex 0 bottom-left
    radius: float = 0.0
    #: walls as rows (x0, y0, x1, y1, nx, ny, offset, 1/length^2): n.p <= offset inside the wall's line
    walls: np.ndarray = field(repr=False, default=None)
    convex: bool = True
    #: indices of the concave (trapping) corners, i.e. vertices with interior angle < pi
    corners: np.ndarray = field(repr=False, default=None)

    # ------------------------------------------------------------------ basic facts
    @property
    def perimeter(self) -> float:
        if self.kind == KIND_CIRCLE:
            return 2.0 * np.pi * self.radius
        return float(np.hypot(self.walls[:, 2] - self.walls[:, 0], self.walls[:, 3] - self.walls[:, 1]).sum())

    @property
    def area(self) -> float:
        if self.kind == KIND_CIRCLE:
            return np.pi * self.radius**2
        x, y = self.vertices[:, 0], self.vertices[:, 1]
        return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))

    @property
    def bounding_box(self) -> tuple[float, float, float, float]:
        if self.kind == KIND_CIRCLE:
            r = self.radius
            return (-r, -r, r, r)
        lo, hi = self.vertices.min(axis=0), self.vertices.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    @property
    def corner_points(self) -> np.ndarray:
        """(K, 2) coordinates of the concave corners."""
        if self.kind == KIND_CIRCLE:
            return np.zeros((0, 2))
        return self.vertices[self.corners]

    @property
    def reflex(self) -> np.ndarray:
        """Indices of the reflex vertices (interior angle > pi): the convex corners of the chamber's
        outline that a rod can pass but not be trapped in (the L-shape's notch).  Vertex i starts wall i."""
        if self.kind == KIND_CIRCLE:
            return np.zeros(0, dtype=np.int64)
        d = self.walls[:, 2:4] - self.walls[:, 0:2]
        din = np.roll(d, 1, axis=0)
        return np.flatnonzero(din[:, 0] * d[:, 1] - din[:, 1] * d[:, 0] < -1e-12)

    @property
    def convex_cover(self) -> np.ndarray:
        """Convex pieces of a non-convex polygon with one reflex vertex, as half-planes: (P, K, 3) of
        (n_x, n_y, offset), a piece's points p having n.p - offset <= 0 for each of its K rows (rows
        past a piece's own walls are (0, 0, 1e300), never violated).  (0, 0, 3) for a circle, a convex
        polygon, or a polygon with several reflex vertices.

        Each wall at the reflex vertex, extended into the chamber until it meets the boundary, cuts
        the polygon into two convex pieces; of the four, those not inside another are kept (the
        L-shape's two arms).  A rod with both ends inside one piece has its body inside it too, so
        within the chamber and clear of every wall: the lane kernel's cheap "certainly inside" test
        for such chambers (dynamics.lanes.advance_lanes), where the margins of the general test run out
        every few steps near a wall.
        """
        key = (self.kind, self.vertices.tobytes())
        if key not in _COVERS:
            _COVERS[key] = _one_notch_cover(self)
        return _COVERS[key]

    def kernel_args(self):
        """The tuple of arrays/scalars the numba kernels take: (kind, walls, radius, convex)."""
        return (np.int64(self.kind), self.walls, float(self.radius), bool(self.convex))

    # ------------------------------------------------------------------ vectorised queries
    def body_depth(self, tail: np.ndarray, head: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        """How far (mm) walls reach into the bodies of rods with these ends (..., 2); 0 where none does.

        A wall crosses a body as in :func:`body_crosses_wall` (a proper crossing, each side by
        more than ``tol``); the depth is then the distance from the rod's line of the crossing
        wall's nearer end (the reflex vertex the body cut through).  Always 0 in a circle or a
        convex polygon.  The frames-level check of the body rule (tests, target ``polygon``).
        """
        t = np.asarray(tail, dtype=float)
        h = np.asarray(head, dtype=float)
        depth = np.zeros(t.shape[:-1])
        if self.kind == KIND_CIRCLE or self.convex:
            return depth
        u = h - t
        ul = np.hypot(u[..., 0], u[..., 1])
        ul = np.where(ul > 0, ul, np.inf)
        for ax, ay, bx, by, nx, ny, off, _ in self.walls:
            et = nx * t[..., 0] + ny * t[..., 1] - off
            eh = nx * h[..., 0] + ny * h[..., 1] - off
            da = (u[..., 0] * (ay - t[..., 1]) - u[..., 1] * (ax - t[..., 0])) / ul
            db = (u[..., 0] * (by - t[..., 1]) - u[..., 1] * (bx - t[..., 0])) / ul
            cross = (
                (np.minimum(et, eh) < -tol)
                & (np.maximum(et, eh) > tol)
                & (np.minimum(da, db) < -tol)
                & (np.maximum(da, db) > tol)
            )
            d = np.minimum(np.abs(da), np.abs(db))
            depth = np.where(cross, np.maximum(depth, d), depth)
        return depth

    def signed_distance(self, p: np.ndarray) -> np.ndarray:
        """Signed distance (mm) of points ``p`` (..., 2) to the boundary: < 0 inside."""
        p = np.asarray(p, dtype=float)
        if self.kind == KIND_CIRCLE:
            return np.hypot(p[..., 0], p[..., 1]) - self.radius
        _, d, _ = self.nearest_segment(p)
        return np.where(self.contains(p, tol=0.0), -d, d)

    def contains(self, p: np.ndarray, tol: float = ON_WALL_TOL) -> np.ndarray:
        """True for points inside the chamber or within ``tol`` mm outside its wall."""
        p = np.asarray(p, dtype=float)
        if self.kind == KIND_CIRCLE:
            return np.hypot(p[..., 0], p[..., 1]) - self.radius <= tol
        x, y = p[..., 0], p[..., 1]
        inside = np.zeros(x.shape, dtype=bool)
        v = self.vertices
        for i in range(len(v)):  # crossing number
            x0, y0 = v[i]
            x1, y1 = v[(i + 1) % len(v)]
            with np.errstate(divide="ignore", invalid="ignore"):
                cond = (y0 > y) != (y1 > y)
                xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
            inside ^= cond & (x < xc)
        if tol > 0:
            _, d, _ = self.nearest_segment(p)
            inside |= d <= tol
        return inside

    def nearest_segment(self, p):
        """Index of the nearest wall, distance to it and the nearest point on it (the first of equal ones).

        One pass over the points in numba (:func:`nearest_segments`); the analysis asks this of
        every sampled head and centre, and the NumPy loop over walls it replaces (15 temporaries
        per wall) was a third of an analysis job's time.  The same arithmetic, so the same numbers.
        """
        p = np.asarray(p, dtype=float)
        shape = p.shape[:-1]
        x = np.ascontiguousarray(p[..., 0]).reshape(-1)
        y = np.ascontiguousarray(p[..., 1]).reshape(-1)
        k, best, q = nearest_segments(x, y, np.ascontiguousarray(self.walls[:, :4]))
        return k.reshape(shape), best.reshape(shape), q.reshape(shape + (2,))

    def nearest_wall(self, p: np.ndarray, nearest=None):
        """Nearest wall of each point: (wall index or -1 for the circle, distance (mm), outward normal (...,2)).

        ``nearest``: :meth:`nearest_segment` of the same points where the caller already has it (the
        analysis asks for the heads' nearest wall three times; a polygon's only).
        """
        p = np.asarray(p, dtype=float)
        if self.kind == KIND_CIRCLE:
            r = np.hypot(p[..., 0], p[..., 1])
            with np.errstate(invalid="ignore", divide="ignore"):
                n = p / r[..., None]
            n = np.where(r[..., None] > 0, n, np.array([1.0, 0.0]))
            return np.full(r.shape, -1), np.abs(self.radius - r), n
        k, d, _ = self.nearest_segment(p) if nearest is None else nearest
        return k, d, self.walls[k][..., 4:6]

    def perimeter_coordinate(self, p: np.ndarray, nearest=None) -> np.ndarray:
        """Perimeter coordinate s (mm) of the nearest boundary point, CCW from the bottom-left vertex (``nearest``: as
        :meth:`nearest_wall`)."""
        p = np.asarray(p, dtype=float)
        if self.kind == KIND_CIRCLE:
            phi = np.arctan2(p[..., 1], p[..., 0])
            return self.radius * np.mod(phi - 1.25 * np.pi, 2 * np.pi)
        k, _, q = self.nearest_segment(p) if nearest is None else nearest
        w = self.walls
        seglen = np.hypot(w[:, 2] - w[:, 0], w[:, 3] - w[:, 1])
        start = np.concatenate([[0.0], np.cumsum(seglen)[:-1]])
        return start[k] + np.hypot(q[..., 0] - w[k, 0], q[..., 1] - w[k, 1])

    def region(self, p: np.ndarray, d_c: float, nearest=None) -> tuple[np.ndarray, np.ndarray]:
        """Region code of each point (REGION_*) and the index (into ``corners``) of its corner, -1 if none
        (``nearest``: as :meth:`nearest_wall`)."""
        p = np.asarray(p, dtype=float)
        d_b = d_c / np.sqrt(2.0)
        cp = self.corner_points
        corner = np.full(p.shape[:-1], -1, dtype=np.int64)
        if len(cp):
            dc = np.hypot(p[..., None, 0] - cp[:, 0], p[..., None, 1] - cp[:, 1])
            kmin = np.argmin(dc, axis=-1)
            near = np.take_along_axis(dc, kmin[..., None], -1)[..., 0] < d_c
            corner = np.where(near, kmin, -1)
        _, dw, _ = self.nearest_wall(p, nearest)
        reg = np.where(dw < d_b, REGION_BOUNDARY, REGION_CENTRE)
        reg = np.where(corner >= 0, REGION_CORNER, reg)
        return reg, corner

    def region_areas(self, d_c: float, resolution: float = 0.05) -> np.ndarray:
        """Areas (mm^2) of the centre, boundary and corner regions.

        Used to normalise occupancy by area (paper Fig. 2(c,d)).  Exact for a circle (an annulus
        of width d_b) and for a rectangle whose four corners are all corner regions with discs
        that do not reach another wall (:meth:`exact_region_areas`: every chamber of the paper);
        for any other chamber counted on a grid of ``resolution`` mm, whose error is
        O(resolution / region width): at the default 0.05 mm the boundary strip (d_b = 2.12 mm) of
        a 30 mm square comes out 1.05 % too small (tests/test_geometry.py).  A pure function of the
        chamber's geometry, d_c and the resolution: computed once per process for each.
        """
        key = (self.kind, self.vertices.tobytes(), float(self.radius), float(d_c), float(resolution))
        if key not in _AREAS:
            exact = self.exact_region_areas(d_c)
            _AREAS[key] = exact if exact is not None else self._region_areas(d_c, resolution)
        return _AREAS[key].copy()

    def exact_region_areas(self, d_c: float) -> np.ndarray | None:
        """Exact (centre, boundary, corner) areas where they have a closed form, else None.

        Circle of radius R: boundary = the annulus R - d_b < r < R, no corners.  Rectangle with a
        corner region at each 90-degree vertex, d_c at most half the shortest side: each corner is a
        quarter disc (pi d_c^2 / 4); each side's strip of width d_b = d_c / sqrt(2) loses at each end
        its overlap with the quarter disc, int_0^d_b sqrt(d_c^2 - y^2) dy = d_b sqrt(d_c^2 - d_b^2) / 2
        + d_c^2 asin(d_b / d_c) / 2 (the d_b x d_b square where two strips meet lies inside the disc).
        """
        d_b = d_c / np.sqrt(2.0)
        if self.kind == KIND_CIRCLE:
            if d_b >= self.radius:
                return None
            boundary = np.pi * (self.radius**2 - (self.radius - d_b) ** 2)
            return np.array([self.area - boundary, boundary, 0.0])
        v = self.vertices
        if len(v) != 4 or len(self.corners) != 4:
            return self._convex_region_areas(d_c)
        e = np.roll(v, -1, axis=0) - v
        sides = np.hypot(e[:, 0], e[:, 1])
        if np.max(np.abs((e * np.roll(e, -1, axis=0)).sum(1))) > 1e-9 * sides.max() ** 2 or d_c > 0.5 * sides.min():
            return None
        ends = d_b * np.sqrt(d_c**2 - d_b**2) / 2 + d_c**2 * np.arcsin(d_b / d_c) / 2
        corner = 4 * np.pi * d_c**2 / 4
        boundary = d_b * sides.sum() - 8 * ends
        return np.array([self.area - corner - boundary, boundary, corner])

    def _convex_region_areas(self, d_c: float) -> np.ndarray | None:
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
        if not self.convex or len(self.corners) != len(self.vertices):
            return None
        d_b = d_c / np.sqrt(2.0)
        v = self.vertices
        n = len(v)
        alpha = interior_angles(self)
        sides = np.hypot(*(np.roll(v, -1, 0) - v).T)
        half_cot = 1.0 / np.tan(alpha / 2)
        # the inner parallel polygon keeps every side; no two corner discs meet
        if np.any(sides - d_b * (half_cot + np.roll(half_cot, -1)) <= 0) or np.any(sides < 2 * d_c):
            return None
        for i in range(n):  # no other wall within d_c + d_b of a vertex
            for k in range(n):
                if k in (i, (i - 1) % n):
                    continue
                w = self.walls[k]
                if w[4] * v[i, 0] + w[5] * v[i, 1] - w[6] > -(d_c + d_b):
                    return None
        corner = float(np.sum(alpha) * d_c**2 / 2)
        inner = self.area - self.perimeter * d_b + d_b**2 * float(np.sum(half_cot))
        u0 = np.arcsin(d_b / d_c)
        phi_m = alpha / 2 - u0
        deep = np.where(phi_m > 0, d_c**2 * phi_m - d_b**2 * (1 / np.tan(u0) - half_cot), 0.0)
        centre = inner - float(np.sum(deep))
        return np.array([centre, self.area - centre - corner, corner])

    def _region_areas(self, d_c: float, resolution: float) -> np.ndarray:
        x0, y0, x1, y1 = self.bounding_box
        xs = np.arange(x0 + resolution / 2, x1, resolution)
        ys = np.arange(y0 + resolution / 2, y1, resolution)
        areas = np.zeros(3)
        for yrow in np.array_split(ys, max(1, len(ys) // 200)):
            gx, gy = np.meshgrid(xs, yrow)
            pts = np.stack([gx.ravel(), gy.ravel()], -1)
            inside = self.contains(pts, tol=0.0)
            reg, _ = self.region(pts[inside], d_c)
            areas += np.bincount(reg, minlength=3) * resolution**2
        return areas


def polygon(vertices, name: str = "polygon") -> Chamber:
    """A simple polygon chamber from CCW vertices (mm).  Raises ``ValueError`` if not simple or not CCW."""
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
    return Chamber(name=name, kind=KIND_POLYGON, vertices=v, walls=walls, convex=convex, corners=corners)


def square(side: float = 40.0, name: str | None = None) -> Chamber:
    """Square chamber [0, side]^2 (paper: l = 40 mm; also 10 and 20 mm, Fig. 2(d))."""
    if not side > 0:
        raise ValueError(f"square side: got {side!r}, need a positive length in mm")
    s = float(side)
    return polygon([(0, 0), (s, 0), (s, s), (0, s)], name=name or f"square{s:g}")


def l_shape(long_side: float = 40.0, name: str | None = None) -> Chamber:
    """L-shaped chamber with two long sides ``long_side`` and a notch of half that size.

    Vertices (for 40 mm): (0,0) (40,0) (40,20) (20,20) (20,40) (0,40).  Five
    concave corners and one convex (reflex) corner at (20, 20).  Our choice for
    the paper's unspecified polygon of Fig. 1(d).
    """
    a = float(long_side)
    h = a / 2
    return polygon([(0, 0), (a, 0), (a, h), (h, h), (h, a), (0, a)], name=name or f"lshape{a:g}")


def regular_vertices(n: int, side: float) -> np.ndarray:
    """CCW vertices (mm) of the regular n-gon of side ``side``, its first edge (0, 0) -> (side, 0).

    Every vertex has interior angle (n - 2) pi / n (60, 90, 108, 120, 135, 150 degrees for n = 3,
    4, 5, 6, 8, 12): the chambers of target corner_angle.  Vertex k is the sum of the first k edge
    vectors side (cos 2 pi j / n, sin 2 pi j / n).
    """
    if not (isinstance(n, (int, np.integer)) and n >= 3):
        raise ValueError(f"regular polygon: got n = {n!r} sides, allowed: an integer >= 3")
    if not side > 0:
        raise ValueError(f"regular polygon side: got {side!r}, need a positive length in mm")
    ang = 2.0 * np.pi * np.arange(n) / n
    edges = float(side) * np.stack([np.cos(ang), np.sin(ang)], -1)
    return np.vstack([np.zeros((1, 2)), np.cumsum(edges[:-1], axis=0)])


def apex_hexagon_vertices(alpha_deg: float, side: float = 40.0) -> np.ndarray:
    """A hexagon with one corner of interior angle ``alpha_deg`` (the apex, at the origin) and five
    equal corners of (720 - alpha)/5 degrees (122-126 for alpha = 90-108), mirror-symmetric about the
    apex's bisector (the y axis): the apex's two walls and their neighbours have length ``side``
    (mm), the two walls meeting on the axis the length that closes it.  Regular polygons give only
    alpha = (n - 2) 180/n; this family gives any alpha in (60, 120) with the wall run into the apex
    the same as in the regular polygons of side ``side``."""
    if not 60.0 < alpha_deg < 120.0:  # the other five then exceed 120 degrees and the hexagon closes
        raise ValueError(f"apex angle: got {alpha_deg!r} deg, allowed: 60 < alpha < 120")
    al = np.radians(alpha_deg)
    turn = np.pi - np.radians((720.0 - alpha_deg) / 5.0)  # exterior angle at each of the five
    d = [np.pi / 2 - al / 2 + k * turn for k in range(3)]  # directions of the right-hand walls
    v1 = side * np.array([np.cos(d[0]), np.sin(d[0])])
    v2 = v1 + side * np.array([np.cos(d[1]), np.sin(d[1])])
    v3 = v2 + (-v2[0] / np.cos(d[2])) * np.array([np.cos(d[2]), np.sin(d[2])])  # onto the axis
    mirror = np.array([-1.0, 1.0])
    return np.array([[0.0, 0.0], v1, v2, v3, v2 * mirror, v1 * mirror])


def interior_angles(chamber: Chamber) -> np.ndarray:
    """Interior angle (rad) at each vertex of a polygon chamber (CCW)."""
    v = chamber.vertices
    a = np.roll(v, 1, axis=0) - v
    b = np.roll(v, -1, axis=0) - v
    turn = np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], (a * b).sum(1))  # angle from b to a, CCW positive
    return np.mod(-turn, 2.0 * np.pi)


def circle(radius: float = 20.0, name: str | None = None) -> Chamber:
    """Circular chamber of radius R centred on the origin (paper: R = 20 mm, Fig. 4, Fig. 6)."""
    if not radius > 0:
        raise ValueError(f"circle radius: got {radius!r}, need a positive length in mm")
    return Chamber(
        name=name or f"circle{radius:g}",
        kind=KIND_CIRCLE,
        vertices=np.zeros((0, 2)),
        radius=float(radius),
        walls=np.zeros((0, 8)),
        convex=True,
        corners=np.zeros(0, dtype=np.int64),
    )


def from_spec(spec: dict) -> Chamber:
    """Build a chamber from a config entry ``{"shape": ..., "size_mm": ...}`` or ``{"shape": "polygon", "vertices":
    ...}``."""
    shape = spec.get("shape")
    name = spec.get("name")
    if shape == "circle":
        return circle(spec["size_mm"], name)
    if shape == "square":
        return square(spec["size_mm"], name)
    if shape == "lshape":
        return l_shape(spec["size_mm"], name)
    if shape == "polygon":
        return polygon(spec["vertices"], name or "polygon")
    raise ValueError(f"chamber shape: got {shape!r}, allowed: 'circle', 'square', 'lshape', 'polygon'")
