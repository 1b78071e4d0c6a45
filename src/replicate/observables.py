"""Observables of a recorded trajectory, as the paper measures them on the worm.

* psi_b (Sec. "Boundary aligning dynamics"): angle between the line from the
  centre to the head and the outward normal of the wall nearest the head;
  positive when the rod points counter-clockwise along the wall (CCW tangent
  t = rot(+90 deg) n), so the upper branch of Fig. 3(b) is CCW motion.
* s: perimeter coordinate of the head, CCW from the bottom-left vertex.
* psi_c (Sec. "Corner trapping and escape"): angle of the centre->head line to
  the outward normal of the *successive* wall of the corner (the wall that
  starts at the corner, "the boundary is assumed to continue along with
  increasing s"), measured so that psi_c = 0 means pointing along that normal,
  psi_c = pi/4 along the corner's bisector and psi_c = pi/2 along the incoming
  wall's normal (pointing into the corner along the successive wall, i.e.
  arriving clockwise).  Escapes show up as psi_c < 0 or > pi/2.
* v_h_par, v_c_par (Fig. 3(c,d)): head and centre velocity along the wall
  (CCW tangent), from displacements over one sampling interval.
* Region occupancy normalised by region area (Fig. 2(c,d)).

What counts as "in contact with the boundary" is not stated (docs/model.md);
:func:`contact_mask` offers ``within_db`` (head within d_b of a
wall, corner regions included; default), ``boundary_region`` (the boundary
region only, corners excluded) and ``head_rule`` (the kernel's head rule acted
since the previous frame).
"""
from __future__ import annotations

import numpy as np

from .geometry import REGION_BOUNDARY, REGION_CORNER, Chamber

CONTACT_RULES = ("within_db", "boundary_region", "head_rule")


def axis_of(theta: np.ndarray) -> np.ndarray:
    return np.stack([np.cos(theta), np.sin(theta)], -1)


def boundary_angle(chamber: Chamber, head: np.ndarray, axis: np.ndarray, nearest=None):
    """psi_b (rad, CCW positive), wall distance of the head (mm) and the wall's outward normal (``nearest``: see
    Chamber.nearest_wall)."""
    _, dist, n = chamber.nearest_wall(head, nearest)
    t = np.stack([-n[..., 1], n[..., 0]], -1)
    psi = np.arctan2((axis * t).sum(-1), (axis * n).sum(-1))
    return psi, dist, n


def corner_angle(chamber: Chamber, corner: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """psi_c (rad) for frames whose head is at concave corner ``corner`` (index into chamber.corners); NaN elsewhere."""
    psi = np.full(corner.shape, np.nan)
    ok = corner >= 0
    if not ok.any():
        return psi
    walls = chamber.walls[chamber.corners[corner[ok]]]  # the wall starting at the corner vertex
    n = walls[:, 4:6]
    t = np.stack([-n[:, 1], n[:, 0]], -1)
    a = axis[ok]
    psi[ok] = np.arctan2(-(a * t).sum(-1), (a * n).sum(-1))
    return psi


def contact_mask(
    rule: str, region: np.ndarray, wall_dist: np.ndarray, d_b: float, contact_steps: np.ndarray
) -> np.ndarray:
    """Frames counted as "head in contact with the boundary" under ``rule`` (see module docstring)."""
    if rule == "within_db":
        return wall_dist < d_b
    if rule == "boundary_region":
        return region == REGION_BOUNDARY
    if rule == "head_rule":
        return contact_steps > 0
    raise ValueError(f"contact rule: got {rule!r}, allowed: {CONTACT_RULES}")


def parallel_velocities(head: np.ndarray, centre: np.ndarray, normal: np.ndarray, dt: float):
    """Velocities (mm/s) of head and centre along the CCW wall tangent between consecutive frames.

    The tangent is that of the wall nearest the head at the first frame of each
    pair; the result has one entry fewer than the frames.
    """
    t = np.stack([-normal[:-1, 1], normal[:-1, 0]], -1)
    vh = (np.diff(head, axis=0) * t).sum(-1) / dt
    vc = (np.diff(centre, axis=0) * t).sum(-1) / dt
    return vh, vc


def occupancy(region: np.ndarray, areas: np.ndarray) -> np.ndarray:
    """Area-normalised probability of each region (centre, boundary, corner), summing to 1.

    p_i = (f_i / A_i) / sum_j (f_j / A_j), f_i the fraction of frames in region i and
    A_i its area: the density of the head in a region relative to the others
    (paper Fig. 2(c,d): "normalized by respective area").
    """
    f = np.bincount(region, minlength=3).astype(float)
    f /= max(1.0, f.sum())
    with np.errstate(invalid="ignore", divide="ignore"):
        dens = np.where(areas > 0, f / areas, 0.0)
    return dens / dens.sum() if dens.sum() > 0 else dens


__all__ = [
    "CONTACT_RULES",
    "REGION_CORNER",
    "axis_of",
    "boundary_angle",
    "contact_mask",
    "corner_angle",
    "occupancy",
    "parallel_velocities",
]


def body_points(fr, burn_in, duration):
    """Head, centre and tail of the frames between burn_in and burn_in + duration (s)."""
    t = fr["t"]
    sel = (t >= burn_in) & (t <= burn_in + duration)
    th = fr["theta"][sel]
    e = np.stack([np.cos(th), np.sin(th)], -1)
    c = fr["centre"][sel]
    half = 0.5 * fr["length"][sel][:, None]
    return c + half * e, c, c - half * e


def notch_passages(chamber, head: np.ndarray, contact: np.ndarray, d_c: float) -> tuple[int, int]:
    """Passages of the head past the chamber's convex corners (reflex vertices): (entered, followed).

    A passage is a run of consecutive samples with the head within ``d_c`` (mm) of a reflex
    vertex.  It is *entered along a wall* when its first sample is in contact (``contact``)
    with the head nearest one of the vertex's two walls, and *followed round* when, besides,
    every sample of it is in contact and its last sample is nearest the other of those walls:
    the rod slid round the corner from one wall onto the next instead of leaving the wall
    there (the paper's Movie S3 and Fig. 1(d): the worm follows the boundary but not across
    the convex corner).  Our own operational definition; 0, 0 where there is no such vertex.
    """
    entered = followed = 0
    if not len(chamber.reflex) or not len(head):
        return 0, 0
    nearest, _, _ = chamber.nearest_wall(head)
    nw = len(chamber.walls)
    for j in chamber.reflex:
        v = chamber.vertices[j]
        walls = ((j - 1) % nw, j)  # the wall ending at the vertex, the wall starting there
        near = np.hypot(head[:, 0] - v[0], head[:, 1] - v[1]) < d_c
        edges = np.diff(np.concatenate([[0], near.astype(np.int8), [0]]))
        for s, e in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1):
            if not (contact[s] and nearest[s] in walls):
                continue
            entered += 1
            if contact[s:e + 1].all() and nearest[e] in walls and nearest[e] != nearest[s]:
                followed += 1
    return entered, followed
