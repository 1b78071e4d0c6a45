"""The lane kernel: L independent rods advanced together (:func:`advance_lanes`; the point
particle's :func:`advance_points`), with a vectorised free step, a short exact route for the common
head-rule case (:func:`fast_lane`) and the reference step (:mod:`.step`) for everything else, all
giving the numbers of :func:`.step.attempt`.  Arithmetic only.  Units: mm, s, rad.

Each step of :func:`advance_lanes`: (1) the first try's normals of every lane, lane by lane, from the
one Generator (3 per lane, 4 with length fluctuations) or from each lane's rows of a given noise array
(tests feed the same draws to the plain reference); (2) the free Euler-Maruyama step of every lane at
once, branch-free so that it vectorises (Taylor cos/sin of the rotation, as in ``_rotate``); (3a) which
lanes are certainly inside after that step: circle and convex polygon, the exact test of
``outside_distance`` (<= 0); other polygons, the last exact distance minus the bound ``reach`` on the
end's motion since (distance is 1-Lipschitz) exceeding SAFE_MARGIN, and under the body rule the same for
the body's distance from the reflex vertices (every point of the rod moves by at most ``reach``); or,
where the chamber has convex pieces (``Chamber.convex_cover``, (P, K, 3) half-planes: a polygon with one
notch), both ends at least SAFE_MARGIN inside one piece (then the body is inside that piece too: inside
the chamber, clear of every wall; near a wall the margins run out every few steps); (3b) a lane
certainly inside takes its step; (3c) any other lane (an end at or beyond a wall, or a rotation step >=
BIG_ROTATION) redoes its step by the fast head rule or with ``full_step``: the head rule, tail redraws
(drawn after the step's first tries, in lane order) and every counter.  All give exactly the numbers of
doing every step in full (``attempt``).  In a four-walled chamber (the square) the inside test and the
fast route get the wall count as a literal 4 (LLVM unrolls their wall loops; the test then runs lane by
lane).
"""
from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit
from numba.extending import intrinsic
from numba.np.arrayobj import make_array, populate_array

from ..walls import (
    ON_WALL_TOL,
    beyond_excess,
    beyond_nearest,
    curved_rod_excess,
    outside_and_nearest,
    polygon_rod_excess,
    settled,
    walls_only,
    zero_normal_target,
)
from .model import (
    C_CONTACT,
    C_STEPS,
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
    SAFE_MARGIN,
)
from .step import (
    cos_sin_series,
    draw_normals,
    full_step,
    onto_target,
    place_on,
    slide_correction,
    store_lane,
    turn,
)


# ====================================================================== kernels
@intrinsic
def borrowed(typingctx, arr):
    """A view of ``arr`` without its reference count (meminfo NULL), for the kernel's hot loop.

    Numba increfs an array bound to an argument of an inlined function and decrefs it after its
    last use there; where its reference-count pruner does not pair the two (``_fast_head_rule``'s
    ``walls``), each wall step paid two atomic operations (measured:
    docs/performance.md, "Measured costs behind design choices").  On a view without meminfo,
    NRT_incref/decref return at once.  Safe only while
    the array it views is alive and never handed out: used inside ``advance_lanes`` on its own
    argument, never returned or stored.
    """
    def codegen(context, builder, sig, args):
        src = make_array(sig.args[0])(context, builder, value=args[0])
        out = make_array(sig.return_type)(context, builder)
        populate_array(out, data=src.data, shape=src.shape, strides=src.strides, itemsize=src.itemsize, meminfo=None)
        return out._getvalue()

    return arr(arr), codegen


# Inlining: the helpers of the common path (free step, rotation, slide correction, the fast head
# rule and its wall queries) are inlined at numba IR level (``inline="always"``): as calls they made
# the head rule much slower.  The rare full step (full_step, _head_rule, place_on, draw_normals and
# the general geometry queries) stays a call: inlining it too lengthened compilation for no
# measurable speed.  The scalar helpers of the free step (cos_sin_series, turn, _rotate_free,
# _reflect_length) are plain numba functions, which LLVM inlines (the free-step loop still
# vectorises, the numbers are the same): numba's own IR inlining of them lengthened compilation for
# no measurable speed.  Measured: docs/performance.md, "Measured costs behind design choices".
@njit(cache=True, inline="always")
def _fast_head_rule(
    x, y, th, l, c, s, hx, hy, kh, x1, y1, th1, l1, c1, s1, mode, zero_normal, per_wall, single, kind, walls, radius,
    nw
):
    """The head rule's common case, exactly as ``full_step`` would do it, or nothing.

    In a circle or a convex polygon, the lane's state before the step (x, y, th, l, c, s) and its
    free proposal (x1, ...) with the head at (hx, hy) more than ON_WALL_TOL beyond the wall: the
    nearest boundary point is the foot of the perpendicular on the most violated wall ``kh`` if
    that foot lies on the wall (see ``geometry.outside_distance``; on the circle, R h/|h|), else
    (the head beyond a vertex) the nearest point of all walls' (``geometry.nearest_branch_free``,
    as ``outside_and_nearest`` finds it); the first correction of ``_head_rule`` towards it for
    realisation ``mode`` (``zero_normal``'s target first where that is the wall rule; then
    slide_excess's or slide_all's ``slide_correction``, or project's ``place_on``).  Returns
    (ok, x2, y2, th2, c2, s2): ok if the new head is on the wall or inside (the test of
    ``_head_rule``'s first fix-up round) and the new tail strictly inside; then the step is done
    with that state.  Otherwise (a second fix-up round, the new head beyond a vertex, the tail at
    or beyond a wall) the caller does the whole step with ``full_step``.  Same arithmetic as that
    path, so the same numbers.

    It takes the state and the run's parameters as numbers, not the arrays S and p, and has one
    exit: an array argument of an inlined function costs an atomic incref/decref pair per call,
    which numba's reference-count pruner does not remove here (the one array left, ``walls``, is
    seen through ``borrowed``).  ``nw`` = walls.shape[0], a literal 4 from the caller in a
    four-walled chamber (``walls.most_violated_of``).  A head beyond a vertex, and every contact
    under slide_all, project and zero_normal, takes this route too (cost per step: docs,
    Performance).
    """
    qx, qy = beyond_nearest(hx, hy, kh, kind, walls, radius)
    if zero_normal:
        qx, qy = zero_normal_target(x + 0.5 * l * c, y + 0.5 * l * s, hx, hy, qx, qy, kind, walls, radius, per_wall)
    if mode == 0:  # slide_excess
        x2, y2, th2, c2, s2 = slide_correction(x1, y1, th1, l1, c1, s1, qx - hx, qy - hy)
    elif mode == 1:  # slide_all
        x2, y2, th2, c2, s2 = slide_correction(x, y, th, l1, c, s, qx - (x + 0.5 * l1 * c), qy - (y + 0.5 * l1 * s))
    else:  # project
        x2, y2, th2, c2, s2 = place_on(x1, y1, th1, l1, qx, qy)
    done = True
    if zero_normal and mode != 2 and not single:  # the literal rule: the head exactly at its target (as _head_rule)
        x2, y2, th2, c2, s2, done = onto_target(x2, y2, th2, l1, c2, s2, qx, qy)
    hx2 = x2 + 0.5 * l1 * c2
    hy2 = y2 + 0.5 * l1 * s2
    tx2 = x2 - 0.5 * l1 * c2
    ty2 = y2 - 0.5 * l1 * s2
    ok = settled(hx2, hy2, tx2, ty2, kind, walls, radius, nw) and done
    return ok, x2, y2, th2, c2, s2


@njit(cache=True, inline="always")
def fast_lane(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, mode, zero_normal, per_wall, single, kind, walls, radius,
               nw):
    """A listed lane's try of ``_fast_head_rule`` (circle or convex polygon): its head (hx, hy) from the
    free proposal, and if the head lies more than ON_WALL_TOL beyond the wall, the fast head rule.
    Returns (ok, x2, y2, th2, c2, s2); not ok: the caller does the step in full."""
    hx = x1 + 0.5 * l1 * c1
    hy = y1 + 0.5 * l1 * s1
    dh, kh = beyond_excess(hx, hy, kind, walls, radius, nw)
    if dh > ON_WALL_TOL:
        return _fast_head_rule(
            x, y, th, l, c, s, hx, hy, kh, x1, y1, th1, l1, c1, s1, mode, zero_normal, per_wall, single, kind, walls,
            radius, nw
        )
    return False, x1, y1, th1, c1, s1


#: Rotation steps at least this large (rad) take the exact cos/sin (see ``_rotate``).
BIG_ROTATION = 0.25

#: What the lane kernels take in three bundles (numba named tuples, built by dynamics.driver): the chamber
#: (``Chamber.kernel_args()`` and ``Chamber.convex_cover``), the normals' source (``noise`` (L, M, 4) rows
#: per lane where ``use_noise``, ``kn`` (L,) the rows used; else the Generator) and where the frames and
#: counters go (``out`` (frames, L, 5), ``counters`` (L, N_COUNTERS), ``csince`` (L,) the head-rule steps
#: since the last frame, carried across calls).
KernelChamber = namedtuple("KernelChamber", ["kind", "walls", "radius", "convex", "cover"])
Draws = namedtuple("Draws", ["noise", "use_noise", "kn"])
Record = namedtuple("Record", ["out", "counters", "csince"])

#: rows of advance_lanes' work array W (N_WORK, L): the first tries' normals, the free proposal (x1, y1,
#: theta1, l1, cos, sin), the bound R on an end's motion, BIG (a rotation step >= BIG_ROTATION), M (the
#: largest excess of an end over the walls) and OK (1: the lane takes its free step)
W_Z0, W_Z1, W_Z2, W_Z3, W_X1, W_Y1, W_TH1, W_L1, W_C1, W_S1, W_R, W_BIG, W_M, W_OK = range(14)
N_WORK = 14


@njit(cache=True, inline="always")
def _first_tries(W, L, rng, noise, use_noise, kn, with_len):
    """Stage (1): every lane's first-try normals, lane by lane, from the Generator (3 per lane, 4 with
    length fluctuations; the fourth row stays 0 without) or from each lane's rows of ``noise``."""
    if use_noise:
        for i in range(L):
            W[W_Z0, i], W[W_Z1, i], W[W_Z2, i], W[W_Z3, i] = draw_normals(rng, noise, use_noise, kn, i, with_len)
    elif with_len:
        for i in range(L):
            W[W_Z0, i] = rng.standard_normal()
            W[W_Z1, i] = rng.standard_normal()
            W[W_Z2, i] = rng.standard_normal()
            W[W_Z3, i] = rng.standard_normal()
    else:
        for i in range(L):
            W[W_Z0, i] = rng.standard_normal()
            W[W_Z1, i] = rng.standard_normal()
            W[W_Z2, i] = rng.standard_normal()


@njit(cache=True, inline="always")
def _convex_excess(W, L, planes, nk):
    """Row W_M: the largest excess over the half-planes ``planes`` (nk, >= 3: n_x, n_y, offset) of either
    end of each lane's free proposal (for a wall, n.(x +- (l/2) e) - c = a +- b, the larger a + |b|), wall
    by wall with the lane loop inside (it vectorises)."""
    for i in range(L):
        W[W_M, i] = -1e300
    for k in range(nk):
        nx = planes[k, 0]
        ny = planes[k, 1]
        off = planes[k, 2]
        for i in range(L):
            v = nx * W[W_X1, i] + ny * W[W_Y1, i] - off + abs(nx * W[W_C1, i] + ny * W[W_S1, i]) * (0.5 * W[W_L1, i])
            W[W_M, i] = v if v > W[W_M, i] else W[W_M, i]


@njit(cache=True, inline="always")
def _certainly_inside(W, S, L, kind, walls, radius, convex, cover, nw, body):
    """Stage (3a), row W_OK: which lanes are certainly inside after their free step, both ends (centre +-
    (l/2) e).  Circle and convex polygon: the exact test up to rounding (~1e-14 mm, far below ON_WALL_TOL,
    so a lane taken as inside is one that the full step leaves free too).  Other polygons: the last exact
    distances less the bound R on the motion since, or both ends inside one convex piece of the chamber."""
    if convex and nw == 4 and walls_only(kind):  # four walls (the square): the test lane by lane, the wall loop
        for i in range(L):  # unrolled (a literal count), so the lane loop is the one that vectorises
            m = polygon_rod_excess(W[W_X1, i], W[W_Y1, i], W[W_C1, i], W[W_S1, i], 0.5 * W[W_L1, i], walls, 4)
            W[W_OK, i] = 1.0 if m <= 0.0 and W[W_BIG, i] == 0.0 else 0.0
    elif convex and not walls_only(kind):  # a curved convex chamber (the circle): lane by lane
        for i in range(L):
            m = curved_rod_excess(W[W_X1, i], W[W_Y1, i], W[W_C1, i], W[W_S1, i], 0.5 * W[W_L1, i], kind, radius)
            W[W_OK, i] = 1.0 if m <= 0.0 and W[W_BIG, i] == 0.0 else 0.0
    elif convex:  # a convex polygon: wall by wall (walls[k, 4:7]: its normal and offset)
        _convex_excess(W, L, walls[:, 4:7], nw)
        for i in range(L):
            W[W_OK, i] = 1.0 if W[W_M, i] <= 0.0 and W[W_BIG, i] == 0.0 else 0.0
    else:
        for i in range(L):
            r = W[W_R, i]
            inside = S[S_MH, i] - r > SAFE_MARGIN and S[S_MT, i] - r > SAFE_MARGIN and W[W_BIG, i] == 0.0
            W[W_OK, i] = 1.0 if inside else 0.0
        if body:  # and the body stays clear of the reflex vertices (geometry.reflex_clearance)
            for i in range(L):
                W[W_OK, i] = W[W_OK, i] if S[S_MB, i] - W[W_R, i] > SAFE_MARGIN else 0.0
        # or both ends inside one convex piece of the chamber (Chamber.convex_cover): then so is
        # the body, inside the chamber and clear of every wall, as the convex test above
        for q in range(cover.shape[0]):
            _convex_excess(W, L, cover[q], cover.shape[1])
            for i in range(L):
                W[W_OK, i] = 1.0 if W[W_M, i] <= -SAFE_MARGIN and W[W_BIG, i] == 0.0 else W[W_OK, i]


@njit(cache=True, inline="always")
def _listed_lanes(S, W, IDX, n, p, kind, walls, radius, convex, mode, zero_normal, per_wall, single, max_retries, rng,
                  draws, with_len, counters, csince):
    """Stage (3c): the lanes not certainly inside, in lane order: the head rule's common case without the
    general machinery (the head beyond one wall, a vertex or the circle, one correction enough, the tail
    inside: ``fast_lane``), or the step in full (its first proposal reused unless BIG); redraws from the
    Generator in lane order.  ``S``, ``W``, ``p``, ``walls`` and ``draws``' arrays are borrowed views."""
    nw = walls.shape[0]
    for j in range(n):
        i = IDX[j]
        pre = W[W_BIG, i] == 0.0
        x1, y1, th1, l1, c1, s1 = W[W_X1, i], W[W_Y1, i], W[W_TH1, i], W[W_L1, i], W[W_C1, i], W[W_S1, i]
        if convex and pre:  # (fast_lane: circle or convex polygon)
            x, y, th, l, c, s = S[S_X, i], S[S_Y, i], S[S_TH, i], S[S_L, i], S[S_C, i], S[S_S, i]
            if nw == 4:  # four walls (the square): a literal count, so LLVM unrolls the wall loops
                ok, x2, y2, th2, c2, s2 = fast_lane(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, mode, zero_normal,
                                                    per_wall, single, kind, walls, radius, 4)
            else:
                ok, x2, y2, th2, c2, s2 = fast_lane(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, mode, zero_normal,
                                                    per_wall, single, kind, walls, radius, nw)
            if ok:
                store_lane(S, i, x2, y2, th2, l1, c2, s2, 0.0, 0.0, 0.0)
                csince[i] += 1
                counters[i, C_CONTACT] += 1
                continue
        csince[i] += full_step(S, i, W[W_Z0, i], W[W_Z1, i], W[W_Z2, i], W[W_Z3, i], pre, x1, y1, th1, l1, c1, s1, p,
                               kind, walls, radius, convex, max_retries, rng, draws.noise, draws.use_noise, draws.kn,
                               with_len, counters)


@njit(cache=True, inline="always")
def _store_frame(S, L, out, frame, csince):
    """Frame ``frame`` of every lane: (x, y, theta, l, head-rule steps since the previous frame)."""
    for i in range(L):
        out[frame, i, 0] = S[S_X, i]
        out[frame, i, 1] = S[S_Y, i]
        out[frame, i, 2] = S[S_TH, i]
        out[frame, i, 3] = S[S_L, i]
        out[frame, i, 4] = csince[i]
        csince[i] = 0


@njit(cache=True)
def advance_lanes(S, nsteps, every, frame0, p, ch, max_retries, rng, draws, record):
    """Advance L independent rods ("lanes") by ``nsteps`` steps, recording every ``every`` steps; returns
    the last frame written (the module docstring says how each step goes).

    ``S`` (N_STATE, L): the lane state, rows S_X ... S_MB (dynamics.model), updated in place; ``p`` the
    parameter vector (RodModel.kernel_params); ``ch`` a :class:`KernelChamber`; ``draws`` a
    :class:`Draws`; ``record`` a :class:`Record`: frames go to ``out[frame0 + 1 + j, lane]``.

    The free step (2) and the commit (3b) stay in this loop: LLVM vectorises them only while their loads
    and stores sit in the loop that owns the arrays.  The stages called from it (1, 3a, 3c and the frames)
    are inlined (numba IR) and see the arrays through views without reference counts (``borrowed``): an
    array argument of an inlined function otherwise costs an atomic incref/decref pair per call.
    """
    L = S.shape[1]
    X, Y, TH, LL, C, SN, MH, MT, MB = S[S_X], S[S_Y], S[S_TH], S[S_L], S[S_C], S[S_S], S[S_MH], S[S_MT], S[S_MB]
    body = p[P_BODY] > 0.0
    with_len = p[P_DL] > 0.0
    vdt, sr, st0, sl, lo, hi = p[P_VDT], p[P_SR], p[P_ST], p[P_SL], p[P_LMIN], p[P_LMAX]
    # translational amplitude st0 (l ka + kb): st0, or st0 l / l_r when D_t follows l (as _free_step)
    ka = 1.0 / p[P_LR] if p[P_FOLLOW] > 0.0 else 0.0
    kb = 0.0 if p[P_FOLLOW] > 0.0 else 1.0
    avdt = abs(vdt)
    mode, zero_normal, per_wall, single = int(p[P_SLIDING]), p[P_WALL] == 1.0, p[P_CORNER] == 1.0, p[P_REAL] == 1.0
    # Work rows: the free-step loop reads and writes few enough distinct arrays that LLVM's runtime alias
    # checks allow it to vectorise (measured: 4 more arrays and it does not).
    W = np.zeros((N_WORK, L))
    Z0, Z1, Z2, Z3, X1, Y1, TH1, L1 = W[W_Z0], W[W_Z1], W[W_Z2], W[W_Z3], W[W_X1], W[W_Y1], W[W_TH1], W[W_L1]
    C1, S1, R, BIG, OK = W[W_C1], W[W_S1], W[W_R], W[W_BIG], W[W_OK]
    IDX = np.empty(L, dtype=np.int64)  # the other lanes, in lane order
    # the arrays handed to the stages, without reference counts (borrowed)
    S_view, W_view, p_view, IDX_view = borrowed(S), borrowed(W), borrowed(p), borrowed(IDX)
    walls_view, cover_view, counters_view = borrowed(ch.walls), borrowed(ch.cover), borrowed(record.counters)
    csince_view, out_view = borrowed(record.csince), borrowed(record.out)
    draws_view = Draws(borrowed(draws.noise), draws.use_noise, borrowed(draws.kn))
    nw = ch.walls.shape[0]
    frame = frame0
    next_frame = every
    for step in range(nsteps):
        _first_tries(W_view, L, rng, draws_view.noise, draws.use_noise, draws_view.kn, with_len)  # (1)
        # (2) free step of every lane: the arithmetic of _free_step, branch-free
        for i in range(L):
            l = LL[i]
            l1 = l + sl * Z3[i]
            l1 = 2.0 * hi - l1 if l1 > hi else l1  # reflecting bounds (_reflect_length)
            l1 = 2.0 * lo - l1 if l1 < lo else l1
            l1 = hi if l1 > hi else l1
            l1 = l1 if with_len else l
            st = st0 * (l * ka + kb)
            c = C[i]
            s = SN[i]
            z0 = Z0[i]
            z1 = Z1[i]
            d = sr * Z2[i]
            cd, sd = cos_sin_series(d)
            c1, s1 = turn(c, s, cd, sd)
            ad = abs(d)
            X1[i] = X[i] + vdt * c + st * (c * z0 - s * z1)
            Y1[i] = Y[i] + vdt * s + st * (s * z0 + c * z1)
            TH1[i] = TH[i] + d
            L1[i] = l1
            C1[i] = c1
            S1[i] = s1
            R[i] = avdt + st * (abs(z0) + abs(z1)) + 0.5 * l1 * ad + 0.5 * abs(l1 - l)
            BIG[i] = 0.0 if ad < BIG_ROTATION else 1.0
        _certainly_inside(W_view, S_view, L, ch.kind, walls_view, ch.radius, ch.convex, cover_view, nw, body)  # (3a)
        # (3b) every lane inside takes its free step (selects, no branches: this loop vectorises); the
        # others are listed in lane order
        for i in range(L):
            ok = OK[i] > 0.0
            X[i] = X1[i] if ok else X[i]
            Y[i] = Y1[i] if ok else Y[i]
            TH[i] = TH1[i] if ok else TH[i]
            LL[i] = L1[i] if ok else LL[i]
            C[i] = C1[i] if ok else C[i]
            SN[i] = S1[i] if ok else SN[i]
        if not ch.convex:
            for i in range(L):
                ok = OK[i] > 0.0
                MH[i] = MH[i] - R[i] if ok else MH[i]
                MT[i] = MT[i] - R[i] if ok else MT[i]
                MB[i] = MB[i] - R[i] if ok else MB[i]
        n = 0
        for i in range(L):
            IDX[n] = i
            n += 0 if OK[i] > 0.0 else 1
        _listed_lanes(S_view, W_view, IDX_view, n, p_view, ch.kind, walls_view, ch.radius, ch.convex, mode, zero_normal,
                      per_wall, single, max_retries, rng, draws_view, with_len, counters_view, csince_view)  # (3c)
        if step + 1 == next_frame:
            next_frame += every
            frame += 1
            _store_frame(S_view, L, out_view, frame, csince_view)
    for i in range(L):
        record.counters[i, C_STEPS] += nsteps
    return frame


@njit(cache=True)
def advance_points(S, nsteps, every, frame0, p, ch, rng, draws, record):
    """Point mode (module docstring): advance L point particles by ``nsteps`` steps, recording
    every ``every`` steps, with the state, bundles, frames and counters of :func:`advance_lanes` (rows
    S_X, S_Y, S_TH, S_L = 0, S_C, S_S of S; a frame's last column the steps at a wall since the previous
    frame).  Normals: three per lane and step, lane by lane, as the rod's first tries."""
    L = S.shape[1]
    vdt = p[P_VDT]
    sr = p[P_SR]
    st = p[P_ST]
    counters, csince = record.counters, record.csince
    frame = frame0
    next_frame = every
    for step in range(nsteps):
        for i in range(L):
            z0, z1, z2, _ = draw_normals(rng, draws.noise, draws.use_noise, draws.kn, i, False)
            c = S[S_C, i]
            s = S[S_S, i]
            x = S[S_X, i] + vdt * c + st * (c * z0 - s * z1)
            y = S[S_Y, i] + vdt * s + st * (s * z0 + c * z1)
            d, qx, qy = outside_and_nearest(x, y, ch.kind, ch.walls, ch.radius, ch.convex)
            if d > 0.0:  # beyond a wall: its nearest boundary point
                x = qx
                y = qy
                csince[i] += 1
                counters[i, C_CONTACT] += 1
            th = S[S_TH, i] + sr * z2
            S[S_X, i] = x
            S[S_Y, i] = y
            S[S_TH, i] = th
            S[S_C, i] = math.cos(th)
            S[S_S, i] = math.sin(th)
        if step + 1 == next_frame:
            next_frame += every
            frame += 1
            for i in range(L):
                record.out[frame, i, 0] = S[S_X, i]
                record.out[frame, i, 1] = S[S_Y, i]
                record.out[frame, i, 2] = S[S_TH, i]
                record.out[frame, i, 3] = 0.0
                record.out[frame, i, 4] = csince[i]
                csince[i] = 0
    for i in range(L):
        counters[i, C_STEPS] += nsteps
    return frame
