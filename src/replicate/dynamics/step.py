"""The reference step: one try of the step rule written out once (:func:`attempt`: the free
Euler-Maruyama step, the head rule in its three realisations and two wall rules, the corner
normal), and the full step with the tail and body rules and their redraws (:func:`full_step`).
``tests/naive.py`` is checked against these, and the lane kernel (:mod:`.lanes`) against them lane
by lane.  Arithmetic only.  Units: mm, s, rad.
"""
from __future__ import annotations

import math

from numba import njit

from ..walls import (
    KIND_CIRCLE,
    ON_WALL_TOL,
    body_crosses_wall,
    foot,
    outside_and_nearest,
    outside_distance,
    reflex_clearance,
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
    """The literal rule with ``corner_normal="per_wall"`` (module docstring, "Corner normal"): the head's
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
    if p[P_BODY] > 0.0 and kind != KIND_CIRCLE and not convex:
        if body_crosses_wall(x1 - 0.5 * l1 * c1, y1 - 0.5 * l1 * s1, x1 + 0.5 * l1 * c1, y1 + 0.5 * l1 * s1, walls):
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
    """Lane i's new state into S (rows x, y, theta, l, cos, sin, head margin, tail margin, body margin)."""
    S[0, i] = x
    S[1, i] = y
    S[2, i] = th
    S[3, i] = l
    S[4, i] = c
    S[5, i] = s
    S[6, i] = mh
    S[7, i] = mt
    S[8, i] = mb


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
    else 0.  Rows 6 and 7 of S (lower bounds on the head's and tail's distance inside
    the walls) and row 8 (on the body's distance from the reflex vertices, under the
    body rule), used only for non-convex polygons, are set to the exact distances.
    """
    x = S[0, i]
    y = S[1, i]
    th = S[2, i]
    l = S[3, i]
    c = S[4, i]
    s = S[5, i]
    body = p[P_BODY] > 0.0 and kind != KIND_CIRCLE and not convex  # the body rule can act (a reflex vertex)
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
            if body_crosses_wall(tx, ty, hx, hy, walls):
                status = STATUS_BODY_OUT
            else:
                mb1 = reflex_clearance(tx, ty, hx, hy, walls)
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
