"""Chambers as data: circle and simple polygons (paper Fig. 1(b-d), Fig. 2(b)).

A chamber is described by arrays, never by its name, so the numba kernels in
:mod:`replicate.dynamics` do not branch on which chamber they run in; the *kind* of
boundary (straight walls or a circle) is switched on in :mod:`replicate.walls`'
primitives only.  What differs between kinds on the Python side is each shape's module
(:mod:`replicate.shapes`: ``circle``, ``polygon``), which :class:`Chamber` asks.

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

from dataclasses import dataclass, field

import numpy as np

from .shapes import SHAPES, SPECS
from .shapes import circle as circle_shape
from .shapes import polygon as polygon_shape

# re-exported: the names geometry has always offered
from .shapes.polygon import MAX_COORD_MM, MIN_CORNER_TURN_RAD, interior_angles  # noqa: F401
from .walls import KIND_CIRCLE, KIND_POLYGON, ON_WALL_TOL, nearest_segments  # noqa: F401

REGION_CENTRE = 0
REGION_BOUNDARY = 1
REGION_CORNER = 2
REGION_NAMES = ("centre", "boundary", "corner")
#: Region areas already computed in this process: (geometry, d_c, resolution) -> areas.
_AREAS: dict = {}


_COVERS: dict = {}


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
    def shape(self):
        """The shape's module (:mod:`replicate.shapes`): what differs between a circle and a polygon."""
        return SHAPES[self.kind]

    @property
    def perimeter(self) -> float:
        return self.shape.perimeter(self)

    @property
    def area(self) -> float:
        return self.shape.area(self)

    @property
    def bounding_box(self) -> tuple[float, float, float, float]:
        return self.shape.bounding_box(self)

    @property
    def corner_points(self) -> np.ndarray:
        """(K, 2) coordinates of the concave corners."""
        return self.shape.corner_points(self)

    @property
    def reflex(self) -> np.ndarray:
        """Indices of the reflex vertices (interior angle > pi): the convex corners of the chamber's
        outline that a rod can pass but not be trapped in (the L-shape's notch).  Vertex i starts wall i."""
        return self.shape.reflex(self)

    @property
    def side_mm(self) -> float:
        """The chamber's size as the analysis files record it: a polygon's mean wall length, a circle's R."""
        return self.shape.side_mm(self)

    def fit_disc(self) -> tuple[float, np.ndarray, float]:
        """What placement.rod_fits bounds the share with: (longest chord, a centre, the radius of a disc
        about that centre clear of every wall)."""
        return self.shape.fit_disc(self)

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
            _COVERS[key] = self.shape.convex_cover(self)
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
        if self.convex:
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
        return self.shape.signed_distance(self, np.asarray(p, dtype=float))

    def contains(self, p: np.ndarray, tol: float = ON_WALL_TOL) -> np.ndarray:
        """True for points inside the chamber or within ``tol`` mm outside its wall."""
        return self.shape.contains(self, np.asarray(p, dtype=float), tol)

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
        return self.shape.nearest_wall(self, np.asarray(p, dtype=float), nearest)

    def wall_nearest(self, p: np.ndarray):
        """:meth:`nearest_segment` of the points where the chamber has walls (what :meth:`nearest_wall`,
        :meth:`perimeter_coordinate` and :meth:`region` take as ``nearest``), else None."""
        return self.shape.wall_nearest(self, np.asarray(p, dtype=float))

    def perimeter_coordinate(self, p: np.ndarray, nearest=None) -> np.ndarray:
        """Perimeter coordinate s (mm) of the nearest boundary point, CCW from the bottom-left vertex (``nearest``: as
        :meth:`nearest_wall`)."""
        return self.shape.perimeter_coordinate(self, np.asarray(p, dtype=float), nearest)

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
        return self.shape.exact_region_areas(self, d_c)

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
    return Chamber(**polygon_shape.fields(vertices, name))


def square(side: float = 40.0, name: str | None = None) -> Chamber:
    """Square chamber [0, side]^2 (paper: l = 40 mm; also 10 and 20 mm, Fig. 2(d))."""
    return Chamber(**polygon_shape.square_fields(side, name))


def l_shape(long_side: float = 40.0, name: str | None = None) -> Chamber:
    """L-shaped chamber with two long sides ``long_side`` and a notch of half that size.

    Vertices (for 40 mm): (0,0) (40,0) (40,20) (20,20) (20,40) (0,40).  Five
    concave corners and one convex (reflex) corner at (20, 20).  Our choice for
    the paper's unspecified polygon of Fig. 1(d).
    """
    return Chamber(**polygon_shape.l_shape_fields(long_side, name))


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


def circle(radius: float = 20.0, name: str | None = None) -> Chamber:
    """Circular chamber of radius R centred on the origin (paper: R = 20 mm, Fig. 4, Fig. 6)."""
    return Chamber(**circle_shape.fields(radius, name))


def from_spec(spec: dict) -> Chamber:
    """Build a chamber from a config entry ``{"shape": ..., "size_mm": ...}`` or ``{"shape": "polygon", "vertices":
    ...}``."""
    shape = spec.get("shape")
    if shape not in SPECS:
        raise ValueError(f"chamber shape: got {shape!r}, allowed: {', '.join(repr(s) for s in SPECS)}")
    return Chamber(**SPECS[shape](spec, spec.get("name")))
