"""An exact trapping time: a point-like active particle pinned at a corner.

Not the paper's model: an independent check of the corner machinery (the engine's wall rule at a
vertex, its noise, its clock) against a number known exactly.  The engine's point mode
(``RodModel(particle="point")``, ``replicate.dynamics`` docstring) moves an active particle with
speed v and heading e(theta); a proposal beyond a wall is replaced by its nearest boundary point,
and the heading diffuses freely with D_r (nothing turns a point at a wall).  Translational noise
off (D_t = 0).

Derivation
----------
1. *Pinning.*  Let V be a vertex of a convex polygon (the chamber's corner, interior angle alpha <
   pi), with outward wall normals n_1, n_2, the angle between them pi - alpha.  A particle at V
   proposes V + v dt e.  Its nearest point of the chamber (near V the chamber is the cone between
   the two walls, a convex set, so "nearest point" is the projection P onto it) is V itself exactly
   when V + v dt e - V = v dt e lies in the normal cone of the chamber at V, N(V) = {a n_1 + b n_2,
   a, b >= 0} (the projection characterisation: P(q) = V iff q - V is in N(V)).  So the particle
   stays at V while e is in N(V), an arc of headings of width w = pi - alpha centred on the
   corner's outward bisector, and leaves (sliding along a wall) the first step it is not.  The
   speed v does not enter.

2. *The heading's exit time.*  theta(t) = theta_0 + sqrt(2 D_r) W(t), a Brownian motion with
   diffusivity D_r, free of the position.  The pinning time T is its exit time from the interval
   (0, w), started at x = theta_0 - (bisector - w/2).  Its mean u(x) = E[T | x] solves the
   backward equation D_r u'' = -1, u(0) = u(w) = 0 (the textbook exit-time problem), so

       E[T | x] = x (w - x) / (2 D_r);   bisector start (x = w/2): w^2 / (8 D_r);
       uniform start (x ~ U(0, w)):      (1/w) int_0^w x (w - x) / (2 D_r) dx = w^2 / (12 D_r).

   Its survival function solves the backward heat equation with absorbing ends; by separation of
   variables, S(t | x) = P(T > t | x) = sum over odd n of 4/(n pi) sin(n pi x / w) exp(-lambda_n t),
   lambda_n = D_r n^2 pi^2 / w^2.  The slowest decay rate of the distribution of T is therefore

       lambda_1 = D_r pi^2 / w^2 = D_r pi^2 / (pi - alpha)^2,

   whatever the start; past t ~ 1/lambda_1 the next mode (n = 3, rate 9 lambda_1) is negligible and
   the mean residual time E[T - t_0 | T > t_0] -> 1/lambda_1.

3. *A time step.*  The engine looks at the heading only at t_n = n dt (the step uses e(theta_n)).
   A Brownian motion watched at discrete times leaves an interval later than the continuous one;
   to first order in sqrt(dt) it behaves as the continuous one on an interval widened by
   beta sigma sqrt(dt) at each end, sigma = sqrt(2 D_r), beta = -zeta(1/2) / sqrt(2 pi) = 0.5826
   (Broadie, Glasserman & Kou 1997; Siegmund 1979).  So the formulas above hold with
   w_eff = w + 2 beta sqrt(2 D_r dt) and x_eff = x + beta sqrt(2 D_r dt) (``dt`` arguments below);
   at dt = 1e-3 s, D_r = 1/s the correction is +0.026 rad on w.

A rod differs in every step of this: it has a length, so a wall turns it (the kinematic model), and
its tail and body must stay inside; trapping is then set by the rod's geometry, not by the cone
alone (target ``corner_angle``).
"""
from __future__ import annotations

import math

import numpy as np

#: -zeta(1/2) / sqrt(2 pi): the shift of a discretely monitored Brownian barrier, in units of sigma sqrt(dt)
BETA = 0.5825971579390106


def cone_width(alpha: float) -> float:
    """Width (rad) of the arc of headings that pins a point particle at a vertex of interior angle alpha (rad)."""
    if not 0.0 < alpha < math.pi:
        raise ValueError(f"alpha: got {alpha!r}, allowed: an interior angle in (0, pi) rad")
    return math.pi - alpha


def _widen(D_r: float, dt: float) -> float:
    return BETA * math.sqrt(2.0 * D_r * dt) if dt > 0 else 0.0


def mean_pinning_time(alpha: float, D_r: float, start: str = "bisector", dt: float = 0.0) -> float:
    """E[T] (s) at a vertex of interior angle ``alpha`` (rad), heading diffusivity ``D_r`` (1/s),
    heading started on the bisector or uniformly over the pinning cone; ``dt`` > 0: the engine's
    discrete time (module docstring, step 3)."""
    w = cone_width(alpha)
    b = _widen(D_r, dt)
    we = w + 2.0 * b
    if start == "bisector":
        return we * we / (8.0 * D_r)
    if start == "uniform":  # x ~ U(b, b + w) on the widened interval (0, we)
        # (1/w) int_b^{b+w} x (we - x) dx / (2 D_r)
        F = lambda x: we * x * x / 2.0 - x ** 3 / 3.0  # noqa: E731
        return (F(b + w) - F(b)) / w / (2.0 * D_r)
    raise ValueError(f"start: got {start!r}, allowed: 'bisector', 'uniform'")


def slowest_decay_rate(alpha: float, D_r: float, dt: float = 0.0) -> float:
    """lambda_1 = D_r pi^2 / w_eff^2 (1/s): the tail P(T > t) ~ exp(-lambda_1 t)."""
    we = cone_width(alpha) + 2.0 * _widen(D_r, dt)
    return D_r * math.pi ** 2 / (we * we)


def first_exit_times(t: np.ndarray, positions: np.ndarray, vertex, tol: float = 1e-9) -> np.ndarray:
    """Per lane, the first recorded time (s) at which the particle is farther than ``tol`` (mm) from
    ``vertex``: positions (F, L, 2) at times t (F,).  NaN where it never left (censored).  The
    exit happened in (t_prev, t]: subtract half a frame interval for an unbiased estimate."""
    d = np.hypot(positions[..., 0] - vertex[0], positions[..., 1] - vertex[1])
    away = d > tol
    first = np.argmax(away, axis=0)
    out = t[first].astype(float)
    out[~away.any(axis=0)] = np.nan
    return out
