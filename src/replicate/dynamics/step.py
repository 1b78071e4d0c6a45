"""The reference step: one try of the step rule written out once (:func:`attempt`: the free
Euler-Maruyama step, the head rule in its three realisations and two wall rules, the corner
normal, whose target is the chamber's: ``walls.zero_normal_target``), and the full step with the
tail and body rules and their redraws (:func:`full_step`).
``tests/naive.py`` is checked against these, and the lane kernel (:mod:`.lanes`) against them lane
by lane.  Arithmetic only.  Units: mm, s, rad.
"""
from __future__ import annotations

import math

from numba import njit

from ..walls import (
    ON_WALL_TOL,
    body_clearance,
    body_crosses,
    outside_and_nearest,
    outside_distance,
    zero_normal_target,
)
from .model import (
    C_BODY,
    C_CONTACT,
    C_EXACT,
    C_FAIL,
    C_REJECT,
    MAX_FIXUPS,
    P_BODY,
    P_CORNER,
    P_DL,
    P_FOLLOW,
    P_LMAX,
    P_LMIN,
    P_LR,
    P_REAL,
    P_SL,
    P_SLIDING,
    P_SR,
    P_ST,
    P_VDT,
    P_WALL,
    S_C,
    S_L,
    S_MB,
    S_MH,
    S_MT,
    S_S,
    S_TH,
    S_X,
    S_Y,
    STATUS_BODY_OUT,
    STATUS_CONTACT,
    STATUS_FREE,
    STATUS_TAIL_OUT,
)


@njit(cache=True)
def _reflect_length(l, lo, hi):
    """Reflect a length into [lo, hi] (reflecting walls of the length diffusion)."""
    if l > hi:
        l = 2.0 * hi - l
    if l < lo:
        l = 2.0 * lo - l
    if l > hi:  # only for a step larger than the interval
        l = hi
    return l


# Taylor coefficients of cos d and sin d (Horner form: multiplications only, no divisions)
_C2, _C4, _C6, _C8, _C10, _C12 = (-1.0 / 2, 1.0 / 24, -1.0 / 720, 1.0 / 40320, -1.0 / 3628800, 1.0 / 479001600)
_S3, _S5, _S7, _S9, _S11, _S13 = (-1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800, 1.0 / 6227020800)


@njit(cache=True, inline="always")
def _rotate(c, s, d):
    """(cos, sin) of theta + d from those of theta: a rotation by d.

    For |d| < 0.25 rad, sin d and cos d from their Taylor series in Horner form
    (multiplications only) instead of libm calls: to order 12/13 (truncation
    < 3e-18; max error against libm 1.1e-16 on [-0.25, 0.25]), or to order 6/7 for
    |d| < 1/64 (truncation < 4e-20; the wall corrections, whose latency this
    halves), then one Newton step back onto the unit circle.  Theta itself is
    carried alongside; ``place_on`` recomputes cos/sin from it.
    """
    if d < 0.015625 and d > -0.015625:  # |d| < 1/64 (every wall correction): to order 6/7, error < 4e-20
        d2 = d * d
        cd = 1.0 + d2 * (_C2 + d2 * (_C4 + d2 * _C6))
        sd = d * (1.0 + d2 * (_S3 + d2 * (_S5 + d2 * _S7)))
        return turn(c, s, cd, sd)
    return _rotate_free(c, s, d)


@njit(cache=True)
def _rotate_free(c, s, d):
    """``_rotate`` for the free step's rotational noise: the full series for every |d| < 0.25.

    The same arithmetic as the lane kernel's vectorised free step, so that a proposal
    is the same number whichever path computes it.
    """
    if d < 0.25 and d > -0.25:
        cd, sd = cos_sin_series(d)
    else:
        cd = math.cos(d)
        sd = math.sin(d)
    return turn(c, s, cd, sd)


@njit(cache=True)
def cos_sin_series(d):
    """cos d and sin d from their Taylor series to order 12/13 in Horner form (for |d| < 0.25)."""
    d2 = d * d
    cd = 1.0 + d2 * (_C2 + d2 * (_C4 + d2 * (_C6 + d2 * (_C8 + d2 * (_C10 + d2 * _C12)))))
    sd = d * (1.0 + d2 * (_S3 + d2 * (_S5 + d2 * (_S7 + d2 * (_S9 + d2 * (_S11 + d2 * _S13))))))
    return cd, sd


@njit(cache=True)
def turn(c, s, cd, sd):
    """(cos, sin) of theta + d from those of theta and of d, with one Newton step back onto the unit circle."""
    c1 = c * cd - s * sd
    s1 = s * cd + c * sd
    f = 1.5 - 0.5 * (c1 * c1 + s1 * s1)
    return c1 * f, s1 * f


@njit(cache=True, inline="always")
def _free_step(x, y, th, l, c, s, z0, z1, z2, z3, p):
    """The unconstrained Euler-Maruyama step (Sec. IV B; Sec. IV E for l).

    Returns the proposed (x, y, theta, l, cos, sin) and ``reach``, an upper bound
    on how far the head or the tail moved (used to skip wall checks far from walls).
    """
    l1 = l
    if p[P_DL] > 0.0:
        l1 = _reflect_length(l + p[P_SL] * z3, p[P_LMIN], p[P_LMAX])
    st = p[P_ST]
    if p[P_FOLLOW] > 0.0:
        st = p[P_ST] * (l * (1.0 / p[P_LR]))  # sqrt(2 D_r l^2/4 dt) = sqrt(2 D_t dt) l / l_r
    vdt = p[P_VDT]
    x1 = x + vdt * c + st * (c * z0 - s * z1)
    y1 = y + vdt * s + st * (s * z0 + c * z1)
    d = p[P_SR] * z2
    th1 = th + d
    c1, s1 = _rotate_free(c, s, d)
    reach = abs(vdt) + st * (abs(z0) + abs(z1)) + 0.5 * l1 * abs(d) + 0.5 * abs(l1 - l)
    return x1, y1, th1, l1, c1, s1, reach


@njit(cache=True, inline="always")
def slide_correction(x, y, th, l, c, s, cx, cy):
    """Realise a head displacement (cx, cy) as an axial translation plus a rotation about the centre.

    Kinematic model (Eq. (2)): the part along the axis e = (c, s) moves the centre
    along e, the part perpendicular to it rotates the rod with lever arm l/2.
    Returns (x, y, theta, cos, sin) after the correction.
    """
    a = cx * c + cy * s  # along the axis
    b = -cx * s + cy * c  # perpendicular to the axis
    d = b * (2.0 / l)  # (the reciprocal is off the dependency chain of a and b)
    c1, s1 = _rotate(c, s, d)
    return x + a * c, y + a * s, th + d, c1, s1


@njit(cache=True, inline="always")
def onto_target(x, y, th, l, c, s, tx, ty):
    """Repeat the slide correction until the head is at the literal rule's target (tx, ty) within
    ON_WALL_TOL (the linearised rotation leaves a second-order residual; it converges quadratically).

    Without it the head would land inside its target by ~(b^2/l) per contact (b the head's normal
    excess), a gap the literal rule then keeps: the head drifts off the wall and the noise-free
    circle's fixed point moved by 2e-5 rad at R = 12 mm, dt = 0.005 s.  Returns (x, y,
    theta, cos, sin, done); not done after MAX_FIXUPS rounds: the caller places the head exactly."""
    for it in range(MAX_FIXUPS):
        ex = tx - (x + 0.5 * l * c)
        ey = ty - (y + 0.5 * l * s)
        if ex * ex + ey * ey <= ON_WALL_TOL * ON_WALL_TOL:
            return x, y, th, c, s, True
        x, y, th, c, s = slide_correction(x, y, th, l, c, s, ex, ey)
    ex = tx - (x + 0.5 * l * c)
    ey = ty - (y + 0.5 * l * s)
    return x, y, th, c, s, ex * ex + ey * ey <= ON_WALL_TOL * ON_WALL_TOL


@njit(cache=True)
def place_on(x, y, th, l, qx, qy):
    """Re-aim the rod from its centre at boundary point q and put its head there (``project``).

    Returns (x, y, theta, cos, sin).
    """
    hx = qx - x
    hy = qy - y
    th_new = math.atan2(hy, hx)
    d = th_new - th
    d -= 2.0 * math.pi * math.floor((d + math.pi) / (2.0 * math.pi))  # keep theta unwrapped
    th_new = th + d
    c = math.cos(th_new)
    s = math.sin(th_new)
    return qx - 0.5 * l * c, qy - 0.5 * l * s, th_new, c, s


@njit(cache=True)
def _head_rule(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, hx, hy, qx, qy, p, kind, walls, radius, convex):
    """The head would leave the chamber: apply the sliding rule (module docstring).

    (x, y, th, l, c, s) is the state before the step, (x1, y1, th1, l1, c1, s1) the
    free proposal whose head (hx, hy) is outside, (qx, qy) the boundary point
    nearest that head.  Returns (x, y, theta, cos, sin, exact).

    Realisation (model.REALISATIONS): ``exact`` repeats the linearised correction until the head is at
    the literal rule's target, and a head still beyond the wall until it is on it (then places it
    exactly); ``single_correction`` applies it once and, where the head is still beyond the wall,
    translates the rod by the head's distance to its nearest boundary point (no rotation).
    """
    single = p[P_REAL] == 1.0
    if p[P_WALL] == 1.0:  # zero_normal: the head keeps its old coordinate along the outward normal
        qx, qy = zero_normal_target(
            x + 0.5 * l * c, y + 0.5 * l * s, hx, hy, qx, qy, kind, walls, radius, p[P_CORNER] == 1.0
        )
    mode = int(p[P_SLIDING])
    if mode == 0:  # slide_excess: remove the escaping part only
        x1, y1, th1, c1, s1 = slide_correction(x1, y1, th1, l1, c1, s1, qx - hx, qy - hy)
    elif mode == 1:  # slide_all: the constrained head motion from the old state
        # the length change moves the head by (l1 - l)/2 along the old axis by itself
        x1, y1, th1, c1, s1 = slide_correction(x, y, th, l1, c, s, qx - (x + 0.5 * l1 * c), qy - (y + 0.5 * l1 * s))
    else:  # project
        x1, y1, th1, c1, s1 = place_on(x1, y1, th1, l1, qx, qy)
    exact = 0
    if single and mode != 2:  # one correction; a head still beyond the wall: the rod translated onto it
        hx = x1 + 0.5 * l1 * c1
        hy = y1 + 0.5 * l1 * s1
        od, qx, qy = outside_and_nearest(hx, hy, kind, walls, radius, convex)
        if od > ON_WALL_TOL:
            x1 = x1 + (qx - hx)
            y1 = y1 + (qy - hy)
        return x1, y1, th1, c1, s1, exact
    if p[P_WALL] == 1.0 and mode != 2:  # the literal rule: the head exactly at its target
        x1, y1, th1, c1, s1, done = onto_target(x1, y1, th1, l1, c1, s1, qx, qy)
        if not done:
            x1, y1, th1, c1, s1 = place_on(x1, y1, th1, l1, qx, qy)
            exact = 1
    # second-order residual: repeat the minimal correction, then place exactly
    for it in range(MAX_FIXUPS + 1):
        hx = x1 + 0.5 * l1 * c1
        hy = y1 + 0.5 * l1 * s1
        od, qx, qy = outside_and_nearest(hx, hy, kind, walls, radius, convex)
        if od <= ON_WALL_TOL:
            break
        if it < MAX_FIXUPS:
            x1, y1, th1, c1, s1 = slide_correction(x1, y1, th1, l1, c1, s1, qx - hx, qy - hy)
        else:
            x1, y1, th1, c1, s1 = place_on(x1, y1, th1, l1, qx, qy)
            exact = 1
    return x1, y1, th1, c1, s1, exact


@njit(cache=True)
def attempt(x, y, th, l, c, s, z0, z1, z2, z3, p, kind, walls, radius, convex):
    """One try of a step from given standard normals, every wall check done in full.

    Returns (x, y, theta, l, cos, sin, status, exact): status 0 free, 1 head
    rule applied, -1 tail outside, -2 a wall through the body (body rule; the caller
    redraws in both cases; the state is unchanged).
    This is the whole step rule; the lane kernel takes a cheaper route to the
    same numbers wherever a rod is certainly away from the walls.
    """
    x1, y1, th1, l1, c1, s1, reach = _free_step(x, y, th, l, c, s, z0, z1, z2, z3, p)
    status = STATUS_FREE
    exact = 0
    hx = x1 + 0.5 * l1 * c1
    hy = y1 + 0.5 * l1 * s1
    od, qx, qy = outside_and_nearest(hx, hy, kind, walls, radius, convex)
    if od > ON_WALL_TOL:
        status = STATUS_CONTACT
        x1, y1, th1, c1, s1, exact = _head_rule(
            x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, hx, hy, qx, qy, p, kind, walls, radius, convex
        )
    if outside_distance(x1 - 0.5 * l1 * c1, y1 - 0.5 * l1 * s1, kind, walls, radius, convex) > ON_WALL_TOL:
        return x, y, th, l, c, s, STATUS_TAIL_OUT, 0
    if p[P_BODY] > 0.0 and not convex:  # the body rule can act only in a non-convex chamber
        if body_crosses(x1 - 0.5 * l1 * c1, y1 - 0.5 * l1 * s1, x1 + 0.5 * l1 * c1, y1 + 0.5 * l1 * s1, kind, walls):
            return x, y, th, l, c, s, STATUS_BODY_OUT, 0
    return x1, y1, th1, l1, c1, s1, status, exact


@njit(cache=True)
def draw_normals(rng, noise, use_noise, kn, i, with_len):
    """The next 4 standard normals of lane i: from the Generator, or row kn[i] of the lane's noise."""
    if use_noise:
        k = kn[i]
        if k >= noise.shape[1]:
            raise ValueError("noise: fewer rows than the run consumes")
        kn[i] = k + 1
        return noise[i, k, 0], noise[i, k, 1], noise[i, k, 2], noise[i, k, 3]
    z0 = rng.standard_normal()
    z1 = rng.standard_normal()
    z2 = rng.standard_normal()
    z3 = rng.standard_normal() if with_len else 0.0
    return z0, z1, z2, z3


@njit(cache=True, inline="always")
def store_lane(S, i, x, y, th, l, c, s, mh, mt, mb):
    """Lane i's new state into S (rows S_X ... S_MB of dynamics.model)."""
    S[S_X, i] = x
    S[S_Y, i] = y
    S[S_TH, i] = th
    S[S_L, i] = l
    S[S_C, i] = c
    S[S_S, i] = s
    S[S_MH, i] = mh
    S[S_MT, i] = mt
    S[S_MB, i] = mb


@njit(cache=True)
def full_step(
    S,
    i,
    z0,
    z1,
    z2,
    z3,
    pre,
    x1,
    y1,
    th1,
    l1,
    c1,
    s1,
    p,
    kind,
    walls,
    radius,
    convex,
    max_retries,
    rng,
    noise,
    use_noise,
    kn,
    with_len,
    counters,
):
    """Lane i's step done in full (every wall check exact), with tail redraws; updates S[:, i].

    The first try uses (z0, z1, z2, z3), already drawn; if ``pre``, its free
    proposal (x1, y1, th1, l1, c1, s1) was already computed (the same arithmetic as
    ``_free_step``).  Redraws take the lane's next numbers (a tail outside, or
    under the body rule a wall through the body).  Returns 1 if the head rule acted,
    else 0.  Rows S_MH and S_MT of S (lower bounds on the head's and tail's distance inside
    the walls) and row S_MB (on the body's distance from the reflex vertices, under the
    body rule), used only for non-convex polygons, are set to the exact distances.
    """
    x = S[S_X, i]
    y = S[S_Y, i]
    th = S[S_TH, i]
    l = S[S_L, i]
    c = S[S_C, i]
    s = S[S_S, i]
    body = p[P_BODY] > 0.0 and not convex  # the body rule can act (a non-convex chamber: a reflex vertex)
    tries = 0
    while True:
        if not pre:
            x1, y1, th1, l1, c1, s1, reach = _free_step(x, y, th, l, c, s, z0, z1, z2, z3, p)
        pre = False
        status = STATUS_FREE
        exact = 0
        hx = x1 + 0.5 * l1 * c1
        hy = y1 + 0.5 * l1 * s1
        od, qx, qy = outside_and_nearest(hx, hy, kind, walls, radius, convex)
        mh1 = -od
        if od > ON_WALL_TOL:
            status = STATUS_CONTACT
            x1, y1, th1, c1, s1, exact = _head_rule(
                x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, hx, hy, qx, qy, p, kind, walls, radius, convex
            )
            mh1 = 0.0  # the head is on the wall (or inside it): distance >= 0
        tx = x1 - 0.5 * l1 * c1
        ty = y1 - 0.5 * l1 * s1
        od = outside_distance(tx, ty, kind, walls, radius, convex)
        mt1 = -od
        mb1 = 0.0
        if od > ON_WALL_TOL:
            status = STATUS_TAIL_OUT
        elif body:
            hx = x1 + 0.5 * l1 * c1
            hy = y1 + 0.5 * l1 * s1
            if body_crosses(tx, ty, hx, hy, kind, walls):
                status = STATUS_BODY_OUT
            else:
                mb1 = body_clearance(tx, ty, hx, hy, kind, walls)
        if status != STATUS_TAIL_OUT and status != STATUS_BODY_OUT:
            break
        counters[i, C_REJECT if status == STATUS_TAIL_OUT else C_BODY] += 1
        tries += 1
        if tries > max_retries:
            break
        z0, z1, z2, z3 = draw_normals(rng, noise, use_noise, kn, i, with_len)
    if status == STATUS_TAIL_OUT or status == STATUS_BODY_OUT:
        counters[i, C_FAIL] += 1  # every redraw failed: the rod stays for this step
        return 0
    store_lane(S, i, x1, y1, th1, l1, c1, s1, mh1, mt1, mb1)
    if status == STATUS_CONTACT:
        counters[i, C_CONTACT] += 1
        counters[i, C_EXACT] += exact
        return 1
    return 0
