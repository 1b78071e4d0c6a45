"""The circle's Python side: what a :class:`replicate.geometry.Chamber` of kind KIND_CIRCLE answers
differently from a polygon (its kernel side: the KIND_CIRCLE branches of :mod:`replicate.walls`).

The circle of radius R is centred on the origin; its perimeter coordinate starts at the bottom-left
point (polar angle 5 pi/4) and runs CCW.  Every function takes the chamber.  Units: mm, rad.
"""
from __future__ import annotations

import numpy as np

from ..walls import KIND_CIRCLE

KIND = KIND_CIRCLE


def fields(radius: float, name: str | None = None) -> dict:
    """The Chamber's fields of the circle of radius R centred on the origin."""
    if not radius > 0:
        raise ValueError(f"circle radius: got {radius!r}, need a positive length in mm")
    return dict(
        name=name or f"circle{radius:g}",
        kind=KIND_CIRCLE,
        vertices=np.zeros((0, 2)),
        radius=float(radius),
        walls=np.zeros((0, 8)),
        convex=True,
        corners=np.zeros(0, dtype=np.int64),
    )


#: config shapes (``chambers.*.shape``) built here: spec, name -> the Chamber's fields
#: what the config shape needs in its chamber spec: key, what is allowed
SPEC_NEEDS = {"circle": ("size_mm", "a positive length (mm)")}
SPECS = {"circle": lambda spec, name: fields(spec["size_mm"], name)}


def perimeter(ch) -> float:
    return 2.0 * np.pi * ch.radius


def area(ch) -> float:
    return np.pi * ch.radius**2


def bounding_box(ch) -> tuple[float, float, float, float]:
    r = ch.radius
    return (-r, -r, r, r)


def corner_points(ch) -> np.ndarray:
    return np.zeros((0, 2))


def reflex(ch) -> np.ndarray:
    return np.zeros(0, dtype=np.int64)


def convex_cover(ch) -> np.ndarray:
    return np.zeros((0, 0, 3))


def signed_distance(ch, p: np.ndarray) -> np.ndarray:
    return np.hypot(p[..., 0], p[..., 1]) - ch.radius


def contains(ch, p: np.ndarray, tol: float) -> np.ndarray:
    return np.hypot(p[..., 0], p[..., 1]) - ch.radius <= tol


def wall_nearest(ch, p: np.ndarray):
    """No walls: the analysis's shared nearest-wall query is not needed (None)."""
    return None


def nearest_wall(ch, p: np.ndarray, nearest=None):
    r = np.hypot(p[..., 0], p[..., 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        n = p / r[..., None]
    n = np.where(r[..., None] > 0, n, np.array([1.0, 0.0]))
    return np.full(r.shape, -1), np.abs(ch.radius - r), n


def perimeter_coordinate(ch, p: np.ndarray, nearest=None) -> np.ndarray:
    phi = np.arctan2(p[..., 1], p[..., 0])
    return ch.radius * np.mod(phi - 1.25 * np.pi, 2 * np.pi)


def exact_region_areas(ch, d_c: float) -> np.ndarray | None:
    """Boundary = the annulus R - d_b < r < R, no corners (None if d_b >= R)."""
    d_b = d_c / np.sqrt(2.0)
    if d_b >= ch.radius:
        return None
    boundary = np.pi * (ch.radius**2 - (ch.radius - d_b) ** 2)
    return np.array([ch.area - boundary, boundary, 0.0])


def side_mm(ch) -> float:
    """The length the analysis files record as the chamber's size: R."""
    return ch.radius


def fit_disc(ch) -> tuple[float, np.ndarray, float]:
    """(longest chord, a centre, the radius of the disc about it inside the chamber): 2R, 0, R."""
    return 2 * ch.radius, np.zeros(2), ch.radius
