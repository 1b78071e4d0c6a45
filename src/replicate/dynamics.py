"""Overdamped self-propelled rod (SPR) in a chamber: the paper's simulation model.

Model (paper Sec. "Rod Dynamics with Translational and Rotational Diffusion",
Eqs. for r-dot and theta-dot; Sec. "Length fluctuations"), Euler-Maruyama with
time step dt, rod centre r, orientation theta (head = r + l/2 e, e = (cos, sin)):

    dr     = v_r e dt + sqrt(2 D_t dt) (e eta_par + e_perp eta_perp)
    dtheta = sqrt(2 D_r dt) xi
    dl     = sqrt(2 D_l dt) zeta,   l kept in [l_min, l_max] by reflection

with independent standard normals eta_par, eta_perp, xi, zeta.  D_t = D_r l_r^2/4
(Sec. IV B) unless given; with ``dt_follows_length`` it is D_r l(t)^2/4.

Boundary rule (Sec. IV B, "if the head end of the rod extends beyond the
confinement, the velocity component normal to the boundary, at the head-end, is
set to zero ... If the tail end of the rod extends beyond the confinement, the
time step is rejected and repeated"), realised as the kinematic model of Sec.
"Kinematic model of boundary alignment": the head's remaining motion is a
translation of the centre along the axis plus a rotation about the centre with
lever arm l/2 (Eq. (2)), which gives dpsi_b/dt = (v_r/l_r) sin 2 psi_b and
v_c_par = v_r sin^3 psi_b (Eq. (6)).  At a concave corner the nearest boundary
point of the escaped head is the vertex, so both walls' normal components are
removed.  Three realisations, selected by ``sliding``:

``"slide_excess"`` (default)
    The ordinary Euler-Maruyama step is kept; only the part of the head's motion
    that would carry it through the wall (head -> nearest boundary point) is
    removed and converted into an axial translation of the centre plus a rotation
    about the centre.  Default because it is the smallest change of the free step
    that enforces the paper's rule: noise that does not push the head through the
    wall acts exactly as in free space.
``"slide_all"``
    The head's whole proposed motion (propulsion and all noise) with the normal
    part removed is realised as an axial translation plus a rotation about the
    centre, starting from the old state.  At the wall the centre's transverse
    noise therefore becomes rotation (an extra rotational diffusion ~ D_t/(l/2)^2).
``"project"``
    The Euler-Maruyama step is kept for the centre; the head is projected onto the
    wall and the rod re-aimed from its new centre at the projected head, the
    centre re-placed l/2 behind it.

What a hit removes, selected by ``wall_rule``: ``"excess"`` (default, all three realisations
above) removes only the part of the motion that would carry the head through the wall, so the head
lands on it; ``"zero_normal"`` reads the paper literally, removing the head's whole velocity
component normal to the boundary (the normal from the nearest boundary point to the escaped head),
so the head keeps its distance to the wall; each realisation then moves the head to that point
instead of the wall point.  The two differ under noise (the first lets the head sit on the wall).
The literal rule keeps the gap exactly: on the circle it removes the radial component (the head
keeps its distance from the centre), and the linearised correction is repeated until the head is at
its target (else it would land a second-order distance inside it, a gap the rule then keeps).

Corner normal (``corner_normal``, under ``zero_normal`` only; issue 24): at a corner the boundary has
two normals.  ``"vertex"`` takes one, the direction from the vertex to the escaped head.
``"per_wall"`` removes the outward component for every wall the proposed head is beyond (the wall
holding its nearest boundary point and that wall's neighbours, those whose line it has crossed):
the Euclidean projection of the head's motion onto the intersection of those walls' half-planes,
simultaneous, not one wall after the other (sequential removal can re-create the first component
where the walls are not perpendicular).  At a square corner with the motion out through both walls
that is the cone's apex: the head keeps its place.  At a convex corner of the chamber (a reflex
vertex: the L-shape's notch) the chamber is the union of the two half-planes, and only the smaller
outward component is removed (the projection onto the union).  On a flat wall and on the circle the
two are the same computation.

All three coincide to first order in dt without noise.  Any second-order residual
penetration left by the linearised rotation is removed by repeating the
``slide_excess`` correction (it converges quadratically), with the exact
``project`` placement as a last resort, so the head is never outside the chamber.

Tail rule (README, open choices): a step whose tail ends outside is
redrawn with fresh noise, at most ``max_retries`` times; if every try fails the
rod stays where it is for that step.  Both are counted and reported.

Body rule (our choice, issue 13; the paper checks the two ends only): the rod is a rigid
segment, so no wall may cross its body.  In a convex chamber that follows from the ends; at a
convex corner of a non-convex chamber (a reflex vertex: the notch of the L-shape) the body could
otherwise pass through the corner while both ends stay inside.  With ``body_rule="redraw"``
(default) a step whose body a wall would cross (``geometry.body_crosses_wall``) is redrawn
exactly as a step whose tail leaves (same ``max_retries``, counted as ``body_rejections``): the
rod cannot cut the corner, it leaves the wall there (as the worm in the paper's Movie S3 does).
``body_rule="none"`` is the ends-only rule, kept for comparison (target ``polygon``).

Point mode (``particle="point"``; not the paper's model: an exact limit to test the corner
machinery against, module ``replicate.pinning``): an active point particle, position r and
heading theta, no length, so no wall-induced turning.  Each step

    r' = r + v_r e dt + sqrt(2 D_t dt) (e eta_par + e_perp eta_perp),  theta' = theta + sqrt(2 D_r dt) xi

(the rod's free step with l = 0, the same three normals per step), and a proposal r' outside the
chamber is replaced by its nearest boundary point ("excess": the motion beyond the wall is
removed; in a convex chamber this is the projection onto the chamber).  The heading never feels
the wall.  At a vertex V of interior angle alpha the projection returns r' to V exactly when the
heading lies in V's normal cone (between the two walls' outward normals, width pi - alpha): the
particle is pinned there while its freely diffusing heading stays in that cone.  Only
``wall_rule="excess"`` and ``D_l = 0`` are defined for a point; tail and body rules do not apply.

Lanes: :func:`simulate_lanes` advances L independent rods together (one lane
each, a structure of arrays) from one Generator; ``_advance_lanes`` documents how
a step is split into a vectorised free step, a short exact route for the common
head-rule case and the full step (``_full_step``) for everything else, all giving
the numbers of ``_attempt``, the step rule written out once.  :func:`simulate` is
the one-rod case.

Units: mm, s, rad.  The kernels do arithmetic only; validation, seeding and
allocation live in :func:`simulate_lanes`.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np
from numba import njit
from numba.extending import intrinsic
from numba.np.arrayobj import make_array, populate_array

from .geometry import (
    KIND_CIRCLE,
    ON_WALL_TOL,
    Chamber,
    _foot,
    _most_violated_of,
    _nearest_branch_free,
    body_crosses_wall,
    outside_and_nearest,
    outside_distance,
    reflex_clearance,
)

SLIDING = {"slide_excess": 0, "slide_all": 1, "project": 2}
#: What a wall hit removes (module docstring): the motion beyond the wall, or the paper's literal
#: words, the head's whole velocity component normal to the boundary
WALL_RULES = {"excess": 0, "zero_normal": 1}

#: Which normals the literal rule removes at a corner (module docstring, "Corner normal"): the
#: one vertex direction, or the outward normal of every wall the proposed head is beyond.
CORNER_NORMALS = {"vertex": 0, "per_wall": 1}

#: What happens to a step whose body a wall would cross (module docstring, "Body rule").
BODY_RULES = {"none": 0, "redraw": 1}

#: The rod of the paper, or the point particle of the exact corner limit (module docstring).
PARTICLES = ("rod", "point")

#: Repetitions of the second-order residual correction before the exact placement.
MAX_FIXUPS = 8

# indices into the float parameter vector handed to the kernel
P_VDT, P_SR, P_ST, P_SL, P_DL, P_LMIN, P_LMAX, P_SLIDING, P_FOLLOW, P_LR, P_WALL, P_BODY, P_CORNER = range(13)
N_PARAMS = 13

#: A wall check is skipped only when the end is certainly farther than this (mm) inside.
SAFE_MARGIN = 1e-9
# counters returned by the kernel
C_STEPS, C_CONTACT, C_REJECT, C_FAIL, C_EXACT, C_BODY = range(6)
N_COUNTERS = 6

STATUS_FREE, STATUS_CONTACT, STATUS_TAIL_OUT, STATUS_BODY_OUT = 0, 1, -1, -2


@dataclass(frozen=True)
class RodModel:
    """Parameters of the SPR model, in the paper's units.

    v_r   propulsion speed (mm/s)                       paper: 1.74 mm/s (Eq. (1) fit)
    l_r   rod length (mm), mean end-to-end length l_e   paper: 15 mm
    D_r   rotational diffusion (1/s);  Pe = v_r/(D_r l_r) (Sec. IV B)
    D_t   translational diffusion (mm^2/s); None -> D_r l_r^2/4 (Sec. IV B)
    D_l   length diffusion (mm^2/s)                     paper: 0 or 3.6 (Sec. IV E)
    l_min, l_max   length bounds (mm); None -> 0.5 l_r, 1.5 l_r (main text; SI: 10, 20)
    dt    time step (s), not stated in the paper
    sliding        head-sliding realisation, see module docstring
    wall_rule      what a wall hit removes: "excess" (the motion beyond the wall) or
                   "zero_normal" (the head's whole normal velocity component), module docstring
    corner_normal  under "zero_normal", which normals a corner removes: "vertex" (one, the vertex
                   direction) or "per_wall" (every wall the head is beyond), module docstring
    dt_follows_length   D_t = D_r l(t)^2/4 with the fluctuating length
    max_retries    redraws of a step whose tail would leave the chamber (or, see body_rule, whose body a wall would cross)
    body_rule      "redraw" (a step whose body a wall would cross is redrawn) or "none" (ends only), module docstring
    particle       "rod" (the paper's model) or "point" (module docstring, "Point mode": no length, no
                   wall-induced turning; give D_t, since D_r l_r^2/4 is the rod's)
    """

    v_r: float = 1.74
    l_r: float = 15.0
    D_r: float = 1.74 / (13.0 * 15.0)
    D_t: float | None = None
    D_l: float = 0.0
    l_min: float | None = None
    l_max: float | None = None
    dt: float = 0.005
    sliding: str = "slide_excess"
    dt_follows_length: bool = False
    max_retries: int = 100
    wall_rule: str = "excess"
    body_rule: str = "redraw"
    corner_normal: str = "vertex"
    particle: str = "rod"

    @classmethod
    def from_peclet(cls, Pe: float, v_r: float = 1.74, l_r: float = 15.0, **kw) -> "RodModel":
        """D_r from the rotational Peclet number Pe = v_r / (D_r l_r) (Sec. IV B)."""
        if not (isinstance(Pe, (int, float)) and math.isfinite(Pe) and Pe > 0):
            raise ValueError(f"Pe: got {Pe!r}, need a finite number > 0")
        return cls(v_r=v_r, l_r=l_r, D_r=v_r / (Pe * l_r), **kw)

    @property
    def peclet(self) -> float:
        return peclet(self.v_r, self.D_r, self.l_r)

    @property
    def D_t_value(self) -> float:
        return translational_diffusion(self.D_r, self.l_r) if self.D_t is None else self.D_t

    @property
    def bounds(self) -> tuple[float, float]:
        lo = 0.5 * self.l_r if self.l_min is None else self.l_min
        hi = 1.5 * self.l_r if self.l_max is None else self.l_max
        return float(lo), float(hi)

    def with_(self, **kw) -> "RodModel":
        return replace(self, **kw)

    def as_dict(self) -> dict:
        return asdict(self)

    def validate(self) -> None:
        """Raise ``ValueError`` naming the parameter, its value and what is allowed."""

        def need(name, ok, allowed):
            if not ok:
                raise ValueError(f"{name}: got {getattr(self, name)!r}, allowed: {allowed}")

        def finite(x):
            return isinstance(x, (int, float, np.floating, np.integer)) and not isinstance(x, bool) and math.isfinite(x)

        need("v_r", finite(self.v_r) and self.v_r >= 0, "a finite speed >= 0 mm/s")
        need("l_r", finite(self.l_r) and self.l_r > 0, "a finite length > 0 mm")
        need("D_r", finite(self.D_r) and self.D_r >= 0, "a finite diffusion coefficient >= 0 1/s")
        need("D_t", self.D_t is None or (finite(self.D_t) and self.D_t >= 0), "None or a finite value >= 0 mm^2/s")
        need("D_l", finite(self.D_l) and self.D_l >= 0, "a finite value >= 0 mm^2/s")
        need("dt", finite(self.dt) and self.dt > 0, "a finite time step > 0 s")
        need("sliding", self.sliding in SLIDING, f"one of {sorted(SLIDING)}")
        need("wall_rule", self.wall_rule in WALL_RULES, f"one of {sorted(WALL_RULES)}")
        need("body_rule", self.body_rule in BODY_RULES, f"one of {sorted(BODY_RULES)}")
        need("corner_normal", self.corner_normal in CORNER_NORMALS, f"one of {sorted(CORNER_NORMALS)}")
        need("corner_normal", self.corner_normal == "vertex" or self.wall_rule == "zero_normal",
             "'vertex' unless wall_rule is 'zero_normal' (the excess rule has no normal to choose)")
        need("particle", self.particle in PARTICLES, f"one of {sorted(PARTICLES)}")
        if self.particle == "point":
            need("wall_rule", self.wall_rule == "excess", "'excess' for a point particle (module docstring, Point mode)")
            need("D_l", self.D_l == 0, "0 for a point particle (it has no length)")
        need("max_retries", isinstance(self.max_retries, (int, np.integer)) and 0 <= self.max_retries <= 10_000, "an integer in [0, 10000]")
        lo, hi = self.bounds
        need("l_min", finite(lo) and 0 < lo <= self.l_r, f"a length in (0, l_r={self.l_r}] mm")
        need("l_max", finite(hi) and hi >= self.l_r, f"a length >= l_r={self.l_r} mm")

    def kernel_params(self) -> np.ndarray:
        p = np.zeros(N_PARAMS)
        lo, hi = self.bounds
        p[P_VDT] = self.v_r * self.dt  # propulsion per step, v_r dt
        p[P_SR] = math.sqrt(2.0 * self.D_r * self.dt)  # rotational noise amplitude
        # translational noise amplitude sqrt(2 D_t dt); scaled by l(t)/l_r if D_t follows l
        p[P_ST] = math.sqrt(2.0 * self.D_t_value * self.dt)
        p[P_SL] = math.sqrt(2.0 * self.D_l * self.dt)  # length noise amplitude
        p[P_DL] = self.D_l
        p[P_LMIN] = lo
        p[P_LMAX] = hi
        p[P_SLIDING] = SLIDING[self.sliding]
        p[P_FOLLOW] = 1.0 if self.dt_follows_length else 0.0
        p[P_LR] = self.l_r
        p[P_WALL] = WALL_RULES[self.wall_rule]
        p[P_BODY] = BODY_RULES[self.body_rule]
        p[P_CORNER] = CORNER_NORMALS[self.corner_normal]
        return p


def peclet(v_r: float, D_r: float, l_r: float) -> float:
    """Rotational Peclet number Pe = v_r / (D_r l_r) (Sec. IV B)."""
    return v_r / (D_r * l_r)


def translational_diffusion(D_r: float, l_r: float) -> float:
    """D_t = D_r l_r^2 / 4 (Sec. IV B, after Baskaran & Marchetti)."""
    return 0.25 * D_r * l_r * l_r


# ====================================================================== kernels
@intrinsic
def _borrowed(typingctx, arr):
    """A view of ``arr`` without its reference count (meminfo NULL), for the kernel's hot loop.

    Numba increfs an array bound to an argument of an inlined function and decrefs it after its
    last use there; where its reference-count pruner does not pair the two (``_fast_head_rule``'s
    ``walls``), each wall step paid two atomic operations, ~6 ns (the fast route in isolation,
    ``bench.fast_route_ns``: 37 ns per call with the array, 30 through this view).  On a view without meminfo, NRT_incref/decref return at once.  Safe only while
    the array it views is alive and never handed out: used inside ``_advance_lanes`` on its own
    argument, never returned or stored.
    """
    def codegen(context, builder, sig, args):
        src = make_array(sig.args[0])(context, builder, value=args[0])
        out = make_array(sig.return_type)(context, builder)
        populate_array(out, data=src.data, shape=src.shape, strides=src.strides, itemsize=src.itemsize, meminfo=None)
        return out._getvalue()

    return arr(arr), codegen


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
    carried alongside; ``_place_on`` recomputes cos/sin from it.
    """
    if d < 0.015625 and d > -0.015625:  # |d| < 1/64 (every wall correction): to order 6/7, error < 4e-20
        d2 = d * d
        cd = 1.0 + d2 * (_C2 + d2 * (_C4 + d2 * _C6))
        sd = d * (1.0 + d2 * (_S3 + d2 * (_S5 + d2 * _S7)))
        return _turn(c, s, cd, sd)
    return _rotate_free(c, s, d)


@njit(cache=True)
def _rotate_free(c, s, d):
    """``_rotate`` for the free step's rotational noise: the full series for every |d| < 0.25.

    The same arithmetic as the lane kernel's vectorised free step, so that a proposal
    is the same number whichever path computes it.
    """
    if d < 0.25 and d > -0.25:
        cd, sd = _cos_sin_series(d)
    else:
        cd = math.cos(d)
        sd = math.sin(d)
    return _turn(c, s, cd, sd)


@njit(cache=True)
def _cos_sin_series(d):
    """cos d and sin d from their Taylor series to order 12/13 in Horner form (for |d| < 0.25)."""
    d2 = d * d
    cd = 1.0 + d2 * (_C2 + d2 * (_C4 + d2 * (_C6 + d2 * (_C8 + d2 * (_C10 + d2 * _C12)))))
    sd = d * (1.0 + d2 * (_S3 + d2 * (_S5 + d2 * (_S7 + d2 * (_S9 + d2 * (_S11 + d2 * _S13))))))
    return cd, sd


@njit(cache=True)
def _turn(c, s, cd, sd):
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
def _slide_correction(x, y, th, l, c, s, cx, cy):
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
def _onto_target(x, y, th, l, c, s, tx, ty):
    """Repeat the slide correction until the head is at the literal rule's target (tx, ty) within
    ON_WALL_TOL (the linearised rotation leaves a second-order residual; it converges quadratically).

    Without it the head would land inside its target by ~(b^2/l) per contact (b the head's normal
    excess), a gap the literal rule then keeps: the head drifts off the wall and the noise-free
    circle's fixed point moved by 2e-5 rad at R = 12 mm, dt = 0.005 s (issue 24).  Returns (x, y,
    theta, cos, sin, done); not done after MAX_FIXUPS rounds: the caller places the head exactly."""
    for it in range(MAX_FIXUPS):
        ex = tx - (x + 0.5 * l * c)
        ey = ty - (y + 0.5 * l * s)
        if ex * ex + ey * ey <= ON_WALL_TOL * ON_WALL_TOL:
            return x, y, th, c, s, True
        x, y, th, c, s = _slide_correction(x, y, th, l, c, s, ex, ey)
    ex = tx - (x + 0.5 * l * c)
    ey = ty - (y + 0.5 * l * s)
    return x, y, th, c, s, ex * ex + ey * ey <= ON_WALL_TOL * ON_WALL_TOL


@njit(cache=True)
def _place_on(x, y, th, l, qx, qy):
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
        t = min(1.0, max(0.0, _foot(qx, qy, walls, k)))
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
            cross = (walls[j, 2] - walls[j, 0]) * (walls[k, 3] - walls[k, 1]) - (walls[j, 3] - walls[j, 1]) * (walls[k, 2] - walls[k, 0])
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
def _zero_normal_target(h0x, h0y, hx, hy, qx, qy, kind, walls, radius, per_wall):
    """Where the head goes under the literal rule: its proposed motion h0 -> h with the component along
    the boundary's outward normal removed, so the head keeps its gap to the wall instead of landing on
    it.  A flat wall: the component along its normal (at a vertex :func:`_outward_normal`'s one
    direction, or with ``per_wall`` :func:`_per_wall_target`).  The circle: the radial component, the
    head keeps its distance from the centre (h scaled back to |h0|); removing the component along
    the fixed normal at q instead moves the head a second-order distance off the curved wall each
    step, which shifted the noise-free fixed point by 6e-5 rad at R = 12 mm, dt = 0.005 s (issue
    24).  Falls back to q if the motion has no outward part."""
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
    """
    if p[P_WALL] == 1.0:  # zero_normal: the head keeps its old coordinate along the outward normal
        qx, qy = _zero_normal_target(x + 0.5 * l * c, y + 0.5 * l * s, hx, hy, qx, qy, kind, walls, radius, p[P_CORNER] == 1.0)
    mode = int(p[P_SLIDING])
    if mode == 0:  # slide_excess: remove the escaping part only
        x1, y1, th1, c1, s1 = _slide_correction(x1, y1, th1, l1, c1, s1, qx - hx, qy - hy)
    elif mode == 1:  # slide_all: the constrained head motion from the old state
        # the length change moves the head by (l1 - l)/2 along the old axis by itself
        x1, y1, th1, c1, s1 = _slide_correction(x, y, th, l1, c, s, qx - (x + 0.5 * l1 * c), qy - (y + 0.5 * l1 * s))
    else:  # project
        x1, y1, th1, c1, s1 = _place_on(x1, y1, th1, l1, qx, qy)
    exact = 0
    if p[P_WALL] == 1.0 and mode != 2:  # the literal rule: the head exactly at its target
        x1, y1, th1, c1, s1, done = _onto_target(x1, y1, th1, l1, c1, s1, qx, qy)
        if not done:
            x1, y1, th1, c1, s1 = _place_on(x1, y1, th1, l1, qx, qy)
            exact = 1
    # second-order residual: repeat the minimal correction, then place exactly
    for it in range(MAX_FIXUPS + 1):
        hx = x1 + 0.5 * l1 * c1
        hy = y1 + 0.5 * l1 * s1
        od, qx, qy = outside_and_nearest(hx, hy, kind, walls, radius, convex)
        if od <= ON_WALL_TOL:
            break
        if it < MAX_FIXUPS:
            x1, y1, th1, c1, s1 = _slide_correction(x1, y1, th1, l1, c1, s1, qx - hx, qy - hy)
        else:
            x1, y1, th1, c1, s1 = _place_on(x1, y1, th1, l1, qx, qy)
            exact = 1
    return x1, y1, th1, c1, s1, exact


@njit(cache=True)
def _attempt(x, y, th, l, c, s, z0, z1, z2, z3, p, kind, walls, radius, convex):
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
        x1, y1, th1, c1, s1, exact = _head_rule(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, hx, hy, qx, qy, p, kind, walls, radius, convex)
    if outside_distance(x1 - 0.5 * l1 * c1, y1 - 0.5 * l1 * s1, kind, walls, radius, convex) > ON_WALL_TOL:
        return x, y, th, l, c, s, STATUS_TAIL_OUT, 0
    if p[P_BODY] > 0.0 and kind != KIND_CIRCLE and not convex:
        if body_crosses_wall(x1 - 0.5 * l1 * c1, y1 - 0.5 * l1 * s1, x1 + 0.5 * l1 * c1, y1 + 0.5 * l1 * s1, walls):
            return x, y, th, l, c, s, STATUS_BODY_OUT, 0
    return x1, y1, th1, l1, c1, s1, status, exact


@njit(cache=True)
def _draw(rng, noise, use_noise, kn, i, with_len):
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
def _store(S, i, x, y, th, l, c, s, mh, mt, mb):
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
def _full_step(S, i, z0, z1, z2, z3, pre, x1, y1, th1, l1, c1, s1, p, kind, walls, radius, convex, max_retries, rng, noise, use_noise, kn, with_len, counters):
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
            x1, y1, th1, c1, s1, exact = _head_rule(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, hx, hy, qx, qy, p, kind, walls, radius, convex)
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
        z0, z1, z2, z3 = _draw(rng, noise, use_noise, kn, i, with_len)
    if status == STATUS_TAIL_OUT or status == STATUS_BODY_OUT:
        counters[i, C_FAIL] += 1  # every redraw failed: the rod stays for this step
        return 0
    _store(S, i, x1, y1, th1, l1, c1, s1, mh1, mt1, mb1)
    if status == STATUS_CONTACT:
        counters[i, C_CONTACT] += 1
        counters[i, C_EXACT] += exact
        return 1
    return 0


# Inlining: the helpers of the common path (free step, rotation, slide correction, the fast head
# rule and its wall queries) are inlined at numba IR level (``inline="always"``): with calls the
# head rule cost twice as much.  The rare full step (_full_step, _head_rule, _place_on, _draw and
# the general geometry queries) stays a call: inlining it too cost 15 s of compilation instead of
# 6 s, for no measurable speed (measured on the 2-core machine, square, Pe = 13 and 150).  The
# scalar helpers of the free step (_cos_sin_series, _turn, _rotate_free, _reflect_length) are plain
# numba functions, which LLVM inlines (the free-step loop still vectorises, the numbers are the
# same): numba's own IR inlining of them cost 1.8 s of the kernels' 12 s compilation, for no
# measurable speed (square, 16 lanes: Pe = 13 24.6-24.9 against 24.6-25.1 ns per step; Pe = 200
# 40.1-41.0 against 39.2-40.6).
@njit(cache=True, inline="always")
def _fast_head_rule(x, y, th, l, c, s, hx, hy, kh, x1, y1, th1, l1, c1, s1, mode, zero_normal, per_wall, kind, walls, radius, nw):
    """The head rule's common case, exactly as ``_full_step`` would do it, or nothing.

    In a circle or a convex polygon, the lane's state before the step (x, y, th, l, c, s) and its
    free proposal (x1, ...) with the head at (hx, hy) more than ON_WALL_TOL beyond the wall: the
    nearest boundary point is the foot of the perpendicular on the most violated wall ``kh`` if
    that foot lies on the wall (see ``geometry.outside_distance``; on the circle, R h/|h|), else
    (the head beyond a vertex) the nearest point of all walls' (``geometry._nearest_branch_free``,
    as ``outside_and_nearest`` finds it); the first correction of ``_head_rule`` towards it for
    realisation ``mode`` (``zero_normal``'s target first where that is the wall rule; then
    slide_excess's or slide_all's ``_slide_correction``, or project's ``_place_on``).  Returns
    (ok, x2, y2, th2, c2, s2): ok if the new head is on the wall or inside (the test of
    ``_head_rule``'s first fix-up round) and the new tail strictly inside; then the step is done
    with that state.  Otherwise (a second fix-up round, the new head beyond a vertex, the tail at
    or beyond a wall) the caller does the whole step with ``_full_step``.  Same arithmetic as that
    path, so the same numbers.

    It takes the state and the run's parameters as numbers, not the arrays S and p, and has one
    exit: an array argument of an inlined function costs an atomic incref/decref pair per call,
    which numba's reference-count pruner did not remove here (three pairs per wall step until
    this change; the one left, ``walls``', is gone with ``_borrowed``; square at Pe = 13: 28.4 -> 27.3
    ns per step).  ``nw`` = walls.shape[0], a literal 4 from the caller in a four-walled chamber
    (``geometry._most_violated_of``).

    The head beyond a vertex took the full step before f3b310a (at Pe = 200 in the square
    5.5 % of all steps, rods held in a corner, ~250 ns each); slide_all, project and
    zero_normal took it at every contact up to a64ab9d (at Pe = 60 in the square: 85, 85 and
    59 ns per step, now 39, 51 and 36; slide_excess 38).
    """
    if kind == KIND_CIRCLE:
        r = np.sqrt(hx * hx + hy * hy)
        qx = radius * hx / r
        qy = radius * hy / r
    else:
        t = _foot(hx, hy, walls, kh)
        if t >= 0.0 and t <= 1.0:
            qx = walls[kh, 0] + t * (walls[kh, 2] - walls[kh, 0])
            qy = walls[kh, 1] + t * (walls[kh, 3] - walls[kh, 1])
        else:  # the head beyond a vertex: its nearest boundary point as outside_and_nearest finds it
            qx, qy = _nearest_branch_free(hx, hy, walls)
    if zero_normal:
        qx, qy = _zero_normal_target(x + 0.5 * l * c, y + 0.5 * l * s, hx, hy, qx, qy, kind, walls, radius, per_wall)
    if mode == 0:  # slide_excess
        x2, y2, th2, c2, s2 = _slide_correction(x1, y1, th1, l1, c1, s1, qx - hx, qy - hy)
    elif mode == 1:  # slide_all
        x2, y2, th2, c2, s2 = _slide_correction(x, y, th, l1, c, s, qx - (x + 0.5 * l1 * c), qy - (y + 0.5 * l1 * s))
    else:  # project
        x2, y2, th2, c2, s2 = _place_on(x1, y1, th1, l1, qx, qy)
    done = True
    if zero_normal and mode != 2:  # the literal rule: the head exactly at its target (as _head_rule)
        x2, y2, th2, c2, s2, done = _onto_target(x2, y2, th2, l1, c2, s2, qx, qy)
    hx2 = x2 + 0.5 * l1 * c2
    hy2 = y2 + 0.5 * l1 * s2
    tx2 = x2 - 0.5 * l1 * c2
    ty2 = y2 - 0.5 * l1 * s2
    if kind == KIND_CIRCLE:
        ok = np.sqrt(hx2 * hx2 + hy2 * hy2) - radius <= ON_WALL_TOL and np.sqrt(tx2 * tx2 + ty2 * ty2) - radius <= 0.0
    else:  # head: inside, or on the wall within ON_WALL_TOL with its foot on it; tail: inside
        m2, k2 = _most_violated_of(hx2, hy2, walls, nw)
        t2 = _foot(hx2, hy2, walls, k2)
        mt, _ = _most_violated_of(tx2, ty2, walls, nw)
        ok = (m2 <= 0.0 or (m2 <= ON_WALL_TOL and t2 >= 0.0 and t2 <= 1.0)) and mt <= 0.0
    ok = ok and done
    return ok, x2, y2, th2, c2, s2


@njit(cache=True, inline="always")
def _fast_lane(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, mode, zero_normal, per_wall, kind, walls, radius, nw):
    """A listed lane's try of ``_fast_head_rule`` (circle or convex polygon): its head (hx, hy) from the
    free proposal, and if the head lies more than ON_WALL_TOL beyond the wall, the fast head rule.
    Returns (ok, x2, y2, th2, c2, s2); not ok: the caller does the step in full."""
    hx = x1 + 0.5 * l1 * c1
    hy = y1 + 0.5 * l1 * s1
    if kind == KIND_CIRCLE:
        dh = np.sqrt(hx * hx + hy * hy) - radius
        kh = 0
    else:
        dh, kh = _most_violated_of(hx, hy, walls, nw)
    if dh > ON_WALL_TOL:
        return _fast_head_rule(x, y, th, l, c, s, hx, hy, kh, x1, y1, th1, l1, c1, s1, mode, zero_normal, per_wall, kind, walls, radius, nw)
    return False, x1, y1, th1, c1, s1


#: Rotation steps at least this large (rad) take the exact cos/sin (see ``_rotate``).
BIG_ROTATION = 0.25


@njit(cache=True)
def _advance_lanes(S, nsteps, every, frame0, p, kind, walls, radius, convex, cover, max_retries, rng, noise, use_noise, kn, out, counters,
                   csince):
    """Advance L independent rods ("lanes") by ``nsteps`` steps, recording every ``every`` steps.

    S (9, L): rows x, y, theta, l, cos theta, sin theta, head margin, tail margin,
    body margin (structure of arrays, updated in place).  Frames go to ``out[frame0 + 1 + j, lane]``
    as (x, y, theta, l, head-rule steps since the previous frame); ``csince`` (L,)
    carries those step counts across calls, ``counters`` (L, N_COUNTERS) the totals.

    Each step: (1) the first try's normals of every lane, lane by lane, from the one
    Generator (3 per lane, 4 with length fluctuations) or from each lane's rows of
    ``noise`` (L, M, 4) in order (``kn`` (L,) counts the rows used; tests feed the
    same draws to the plain reference); (2) the free Euler-Maruyama step of every lane
    at once, branch-free so that it vectorises (Taylor cos/sin of the rotation, as in
    ``_rotate``); (3) a lane whose head and tail are certainly inside after that step
    takes it; any other lane (an end at or beyond a wall, or a rotation step
    >= BIG_ROTATION) redoes its step with ``_full_step``: the head rule, tail redraws
    (drawn after the step's first tries, in lane order) and every counter.  "Certainly
    inside": circle and convex polygon, the exact test of ``outside_distance`` (<= 0);
    other polygons, the last exact distance minus the bound ``reach`` on the end's
    motion since (distance is 1-Lipschitz) exceeding SAFE_MARGIN, and under the body rule
    the same for the body's distance from the reflex vertices (every point of the rod
    moves by at most ``reach``); or, where the chamber has convex pieces
    (``cover`` = ``Chamber.convex_cover``, (P, K, 3) half-planes: a polygon with one
    notch), both ends at least SAFE_MARGIN inside one piece, the convex test of each
    piece (then the body is inside that piece too: inside the chamber, clear of every
    wall; near a wall the margins run out every few steps, and until 04e7c03 such
    lanes took the full step).  All give exactly
    the numbers of doing every step in full (``_attempt``).

    In a four-walled chamber (the square) the inside test and the fast route get the wall count
    as a literal 4 (LLVM unrolls their wall loops; the test then runs lane by lane); the fast
    route and the full step see the arrays through views without reference counts (``_borrowed``).
    """
    L = S.shape[1]
    X = S[0]
    Y = S[1]
    TH = S[2]
    LL = S[3]
    C = S[4]
    SN = S[5]
    MH = S[6]
    MT = S[7]
    MB = S[8]
    body = p[P_BODY] > 0.0
    with_len = p[P_DL] > 0.0
    vdt = p[P_VDT]
    sr = p[P_SR]
    st0 = p[P_ST]
    sl = p[P_SL]
    lo = p[P_LMIN]
    hi = p[P_LMAX]
    # translational amplitude st0 (l ka + kb): st0, or st0 l / l_r when D_t follows l (as _free_step)
    ka = 1.0 / p[P_LR] if p[P_FOLLOW] > 0.0 else 0.0
    kb = 0.0 if p[P_FOLLOW] > 0.0 else 1.0
    avdt = abs(vdt)
    exact_inside = kind == KIND_CIRCLE or convex
    nw = walls.shape[0]
    # Work arrays: the free-step loop reads and writes few enough distinct arrays that
    # LLVM's runtime alias checks allow it to vectorise (measured: 4 more arrays and it
    # does not); head and tail positions are filled in a second loop.
    Z0 = np.zeros(L)
    Z1 = np.zeros(L)
    Z2 = np.zeros(L)
    Z3 = np.zeros(L)
    X1 = np.empty(L)
    Y1 = np.empty(L)
    TH1 = np.empty(L)
    L1 = np.empty(L)
    C1 = np.empty(L)
    S1 = np.empty(L)
    R = np.empty(L)
    BIG = np.empty(L)
    M = np.empty(L)  # max over the walls of how far an end lies beyond a wall (convex); |end|^2 - R^2 (circle)
    OK = np.empty(L)  # 1.0: the lane takes its free step as proposed
    IDX = np.empty(L, dtype=np.int64)  # the other lanes, in lane order
    fast_head = exact_inside
    mode = int(p[P_SLIDING])
    zero_normal = p[P_WALL] == 1.0
    per_wall = p[P_CORNER] == 1.0
    # the arrays handed to the fast head rule and the full step, without reference counts (_borrowed):
    # each call would otherwise incref and decref them, two atomic operations per array
    walls_view = _borrowed(walls)
    S_view = _borrowed(S)
    p_view = _borrowed(p)
    noise_view = _borrowed(noise)
    kn_view = _borrowed(kn)
    counters_view = _borrowed(counters)
    r2 = radius * radius
    frame = frame0
    next_frame = every
    for step in range(nsteps):
        # (1) first tries' normals
        if use_noise:
            for i in range(L):
                Z0[i], Z1[i], Z2[i], Z3[i] = _draw(rng, noise, use_noise, kn, i, with_len)
        elif with_len:
            for i in range(L):
                Z0[i] = rng.standard_normal()
                Z1[i] = rng.standard_normal()
                Z2[i] = rng.standard_normal()
                Z3[i] = rng.standard_normal()
        else:
            for i in range(L):
                Z0[i] = rng.standard_normal()
                Z1[i] = rng.standard_normal()
                Z2[i] = rng.standard_normal()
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
            cd, sd = _cos_sin_series(d)
            c1, s1 = _turn(c, s, cd, sd)
            ad = abs(d)
            X1[i] = X[i] + vdt * c + st * (c * z0 - s * z1)
            Y1[i] = Y[i] + vdt * s + st * (s * z0 + c * z1)
            TH1[i] = TH[i] + d
            L1[i] = l1
            C1[i] = c1
            S1[i] = s1
            R[i] = avdt + st * (abs(z0) + abs(z1)) + 0.5 * l1 * ad + 0.5 * abs(l1 - l)
            BIG[i] = 0.0 if ad < BIG_ROTATION else 1.0
        # (3a) which lanes are certainly inside: both ends (head and tail at centre +- (l/2) e).
        # Circle and convex polygon: the exact test up to rounding (~1e-14 mm, far below
        # ON_WALL_TOL, so a lane taken as inside is one that the full step leaves free too);
        # for a wall k, n.(x +- (l/2) e) - c = a +- b, the larger end a + |b|.  Other
        # polygons: the last exact distances less the bound on the motion since.
        if kind == KIND_CIRCLE:
            for i in range(L):
                hl = 0.5 * L1[i]
                ax = X1[i]
                ay = Y1[i]
                far = ax * ax + ay * ay + hl * hl + 2.0 * hl * abs(ax * C1[i] + ay * S1[i]) - r2  # |end|^2 - R^2
                OK[i] = 1.0 if far <= 0.0 and BIG[i] == 0.0 else 0.0
        elif convex and nw == 4:  # four walls (the square): the same test lane by lane, the wall loop
            for i in range(L):       # unrolled (a literal count), so the lane loop is the one that vectorises
                m = -1e300
                for k in range(4):
                    nx = walls[k, 4]
                    ny = walls[k, 5]
                    v = nx * X1[i] + ny * Y1[i] - walls[k, 6] + abs(nx * C1[i] + ny * S1[i]) * (0.5 * L1[i])
                    m = v if v > m else m
                OK[i] = 1.0 if m <= 0.0 and BIG[i] == 0.0 else 0.0
        elif convex:
            for i in range(L):
                M[i] = -1e300
            for k in range(nw):
                nx = walls[k, 4]
                ny = walls[k, 5]
                off = walls[k, 6]
                for i in range(L):
                    v = nx * X1[i] + ny * Y1[i] - off + abs(nx * C1[i] + ny * S1[i]) * (0.5 * L1[i])
                    M[i] = v if v > M[i] else M[i]
            for i in range(L):
                OK[i] = 1.0 if M[i] <= 0.0 and BIG[i] == 0.0 else 0.0
        else:
            for i in range(L):
                OK[i] = 1.0 if MH[i] - R[i] > SAFE_MARGIN and MT[i] - R[i] > SAFE_MARGIN and BIG[i] == 0.0 else 0.0
            if body:  # and the body stays clear of the reflex vertices (geometry.reflex_clearance)
                for i in range(L):
                    OK[i] = OK[i] if MB[i] - R[i] > SAFE_MARGIN else 0.0
            # or both ends inside one convex piece of the chamber (Chamber.convex_cover): then so is
            # the body, inside the chamber and clear of every wall, as the convex test above
            for q in range(cover.shape[0]):
                for i in range(L):
                    M[i] = -1e300
                for k in range(cover.shape[1]):
                    nx = cover[q, k, 0]
                    ny = cover[q, k, 1]
                    off = cover[q, k, 2]
                    for i in range(L):
                        v = nx * X1[i] + ny * Y1[i] - off + abs(nx * C1[i] + ny * S1[i]) * (0.5 * L1[i])
                        M[i] = v if v > M[i] else M[i]
                for i in range(L):
                    OK[i] = 1.0 if M[i] <= -SAFE_MARGIN and BIG[i] == 0.0 else OK[i]
        # (3b) every lane inside takes its free step (selects, no branches: this loop
        # vectorises); the others are listed in lane order
        for i in range(L):
            ok = OK[i] > 0.0
            X[i] = X1[i] if ok else X[i]
            Y[i] = Y1[i] if ok else Y[i]
            TH[i] = TH1[i] if ok else TH[i]
            LL[i] = L1[i] if ok else LL[i]
            C[i] = C1[i] if ok else C[i]
            SN[i] = S1[i] if ok else SN[i]
        if not exact_inside:
            for i in range(L):
                ok = OK[i] > 0.0
                MH[i] = MH[i] - R[i] if ok else MH[i]
                MT[i] = MT[i] - R[i] if ok else MT[i]
                MB[i] = MB[i] - R[i] if ok else MB[i]
        n = 0
        for i in range(L):
            IDX[n] = i
            n += 0 if OK[i] > 0.0 else 1
        # (3c) the listed lanes: the head rule's common case without the general machinery
        # (the head beyond one wall, a vertex or the circle, one correction enough, the
        # tail inside: _fast_head_rule), or the step in full (its first proposal reused
        # unless BIG); redraws from the Generator in lane order
        for j in range(n):
            i = IDX[j]
            if fast_head and BIG[i] == 0.0:
                if nw == 4:  # four walls (the square): a literal count, so LLVM unrolls the wall loops
                    ok, x2, y2, th2, c2, s2 = _fast_lane(X[i], Y[i], TH[i], LL[i], C[i], SN[i], X1[i], Y1[i], TH1[i], L1[i], C1[i], S1[i], mode,
                                                         zero_normal, per_wall, kind, walls_view, radius, 4)
                else:
                    ok, x2, y2, th2, c2, s2 = _fast_lane(X[i], Y[i], TH[i], LL[i], C[i], SN[i], X1[i], Y1[i], TH1[i], L1[i], C1[i], S1[i], mode,
                                                         zero_normal, per_wall, kind, walls_view, radius, nw)
                if ok:
                    _store(S, i, x2, y2, th2, L1[i], c2, s2, 0.0, 0.0, 0.0)
                    csince[i] += 1
                    counters[i, C_CONTACT] += 1
                    continue
            csince[i] += _full_step(S_view, i, Z0[i], Z1[i], Z2[i], Z3[i], BIG[i] == 0.0, X1[i], Y1[i], TH1[i], L1[i], C1[i], S1[i], p_view,
                                    kind, walls_view, radius, convex, max_retries, rng, noise_view, use_noise, kn_view, with_len, counters_view)
        if step + 1 == next_frame:
            next_frame += every
            frame += 1
            for i in range(L):
                out[frame, i, 0] = X[i]
                out[frame, i, 1] = Y[i]
                out[frame, i, 2] = TH[i]
                out[frame, i, 3] = LL[i]
                out[frame, i, 4] = csince[i]
                csince[i] = 0
    for i in range(L):
        counters[i, C_STEPS] += nsteps
    return frame


@njit(cache=True)
def _advance_points(S, nsteps, every, frame0, p, kind, walls, radius, convex, rng, noise, use_noise, kn, out, counters, csince):
    """Point mode (module docstring): advance L point particles by ``nsteps`` steps, recording
    every ``every`` steps, with the state, frames and counters of :func:`_advance_lanes` (rows x,
    y, theta, l = 0, cos, sin of S; a frame's last column the steps at a wall since the previous
    frame).  Normals: three per lane and step, lane by lane, as the rod's first tries."""
    L = S.shape[1]
    vdt = p[P_VDT]
    sr = p[P_SR]
    st = p[P_ST]
    frame = frame0
    next_frame = every
    for step in range(nsteps):
        for i in range(L):
            z0, z1, z2, _ = _draw(rng, noise, use_noise, kn, i, False)
            c = S[4, i]
            s = S[5, i]
            x = S[0, i] + vdt * c + st * (c * z0 - s * z1)
            y = S[1, i] + vdt * s + st * (s * z0 + c * z1)
            d, qx, qy = outside_and_nearest(x, y, kind, walls, radius, convex)
            if d > 0.0:  # beyond a wall: its nearest boundary point
                x = qx
                y = qy
                csince[i] += 1
                counters[i, C_CONTACT] += 1
            th = S[2, i] + sr * z2
            S[0, i] = x
            S[1, i] = y
            S[2, i] = th
            S[4, i] = math.cos(th)
            S[5, i] = math.sin(th)
        if step + 1 == next_frame:
            next_frame += every
            frame += 1
            for i in range(L):
                out[frame, i, 0] = S[0, i]
                out[frame, i, 1] = S[1, i]
                out[frame, i, 2] = S[2, i]
                out[frame, i, 3] = 0.0
                out[frame, i, 4] = csince[i]
                csince[i] = 0
    for i in range(L):
        counters[i, C_STEPS] += nsteps
    return frame


# ====================================================================== public wrapper
@dataclass
class Trajectory:
    """Recorded frames of one run.  Angles in rad (theta unwrapped), lengths in mm, times in s."""

    t: np.ndarray
    centre: np.ndarray  # (F, 2)
    theta: np.ndarray
    length: np.ndarray
    contact_steps: np.ndarray  # steps with the head rule active since the previous frame
    final_state: np.ndarray  # [x, y, theta, l] after the last step: the next shard's start
    counters: dict

    @property
    def axis(self) -> np.ndarray:
        return np.stack([np.cos(self.theta), np.sin(self.theta)], -1)

    @property
    def head(self) -> np.ndarray:
        return self.centre + 0.5 * self.length[:, None] * self.axis

    @property
    def tail(self) -> np.ndarray:
        return self.centre - 0.5 * self.length[:, None] * self.axis

    @property
    def contact(self) -> np.ndarray:
        """Wall-contact flag per frame: the head rule acted since the previous frame."""
        return self.contact_steps > 0


def _steps(duration: float, dt: float, name: str) -> int:
    n = duration / dt
    k = int(round(n))
    if not (math.isfinite(n) and k >= 0 and abs(n - k) <= 1e-9 * max(1.0, n)):
        raise ValueError(f"{name}: got {duration!r} s, allowed: a whole multiple (>= 0) of dt={dt!r} s")
    return k


def random_initial_state(chamber: Chamber, model: RodModel, rng: np.random.Generator, max_tries: int = 100_000) -> np.ndarray:
    """Uniform centre in the bounding box and uniform angle, redrawn until head and tail are inside
    (and, under the body rule, no wall crosses the body)."""
    x0, y0, x1, y1 = chamber.bounding_box
    if model.particle == "point":  # uniform position inside, uniform heading; length 0
        for _ in range(max_tries):
            pos = np.array([rng.uniform(x0, x1), rng.uniform(y0, y1)])
            th = rng.uniform(-np.pi, np.pi)
            if chamber.contains(pos[None], tol=0.0)[0]:
                return np.array([pos[0], pos[1], th, 0.0])
        raise ValueError(f"chamber {chamber.name!r}: no point inside found in {max_tries} uniform tries")
    half = 0.5 * model.l_r
    for _ in range(max_tries):
        cx = rng.uniform(x0, x1)
        cy = rng.uniform(y0, y1)
        th = rng.uniform(-np.pi, np.pi)
        e = np.array([np.cos(th), np.sin(th)])
        ends = np.array([[cx, cy] + half * e, [cx, cy] - half * e])
        if np.all(chamber.contains(ends, tol=0.0)) and not _body_out(chamber, model, ends):
            return np.array([cx, cy, th, model.l_r])
    raise ValueError(
        f"l_r: got {model.l_r!r} mm, a rod of this length cannot be placed in chamber {chamber.name!r} "
        f"(no placement with both ends inside in {max_tries} uniform tries)"
    )


#: How a run's rods may start (an experiment's ``start``): uniform (default, random_initial_state),
#: or at a corner's vertex (vertex_state)
STARTS = ("uniform", "vertex")


def vertex_state(chamber: Chamber, model: RodModel, corner: int = 0, inset: float = 1e-6) -> np.ndarray:
    """A rod (or point) with its head at concave corner ``corner``'s vertex, on the corner's bisector
    pointing into the vertex, ``inset`` mm inside; length l_r (0 for a point).  The start of the
    trapping-from-the-vertex runs (target corner_angle: with D_t = 0, does the rod ever leave?)."""
    if len(chamber.corners) == 0:
        raise ValueError(f"start: 'vertex' needs a chamber with a concave corner; {chamber.name!r} has none")
    k = int(chamber.corners[corner])
    n = len(chamber.vertices)
    v = chamber.vertices[k]
    a = chamber.vertices[(k - 1) % n] - v
    b = chamber.vertices[(k + 1) % n] - v
    bis = a / np.linalg.norm(a) + b / np.linalg.norm(b)  # into the chamber along the bisector
    bis /= np.linalg.norm(bis)
    th = math.atan2(-bis[1], -bis[0])  # the rod points at the vertex
    length = 0.0 if model.particle == "point" else model.l_r
    head = v + inset * bis
    centre = head + 0.5 * length * bis
    return _check_initial(chamber, model, [centre[0], centre[1], th, length])


def start_states(chamber: Chamber, model: RodModel, start: str | None, lanes: int) -> np.ndarray | None:
    """The (lanes, 4) start states of ``start`` (STARTS); None for "uniform" (drawn by simulate_lanes)."""
    if start in (None, "uniform"):
        return None
    if start == "vertex":
        return np.tile(vertex_state(chamber, model), (lanes, 1))
    raise ValueError(f"start: got {start!r}, allowed: {STARTS}")


def _check_initial(chamber: Chamber, model: RodModel, initial) -> np.ndarray:
    state = np.array(initial, dtype=float).copy()
    if state.shape != (4,) or not np.all(np.isfinite(state)):
        raise ValueError(f"initial: got {initial!r}, allowed: finite [x, y, theta, l]")
    if model.particle == "point":
        if state[3] != 0.0:
            raise ValueError(f"initial: got length {state[3]!r} mm, allowed: 0 for a point particle")
        if not chamber.contains(state[None, :2])[0]:
            raise ValueError(f"initial: got {initial!r}, allowed: a point inside chamber {chamber.name!r} (or on its wall)")
        return state
    lo, hi = model.bounds
    if not lo <= state[3] <= hi:
        raise ValueError(f"initial: length {state[3]!r} mm outside [l_min, l_max] = [{lo}, {hi}] mm")
    e = np.array([np.cos(state[2]), np.sin(state[2])])
    ends = np.array([state[:2] + 0.5 * state[3] * e, state[:2] - 0.5 * state[3] * e])
    if not np.all(chamber.contains(ends)):
        raise ValueError(f"initial: got {initial!r}, allowed: a rod with head and tail inside chamber {chamber.name!r}")
    if _body_out(chamber, model, ends):
        raise ValueError(f"initial: got {initial!r}, allowed: a rod whose body no wall of chamber {chamber.name!r} crosses (body_rule)")
    return state


def _body_out(chamber: Chamber, model: RodModel, ends: np.ndarray) -> bool:
    """A wall crosses the body of the rod with these ends [head, tail], under the body rule."""
    if model.body_rule == "none" or chamber.kind == KIND_CIRCLE or chamber.convex:
        return False
    (hx, hy), (tx, ty) = ends
    return bool(body_crosses_wall(float(tx), float(ty), float(hx), float(hy), chamber.walls))


@dataclass
class Lanes:
    """Recorded frames of L rods simulated together (one lane each).  Units as :class:`Trajectory`.

    ``frames`` (F, L, 5): x, y, theta (unwrapped), l, head-rule steps since the previous frame.
    """

    t: np.ndarray
    frames: np.ndarray
    final_state: np.ndarray  # (L, 4)
    counters: np.ndarray  # (L, N_COUNTERS): steps, contact_steps, tail_rejections, tail_failures, exact_placements, body_rejections

    COUNTER_NAMES = ("steps", "contact_steps", "tail_rejections", "tail_failures", "exact_placements", "body_rejections")

    @property
    def n_lanes(self) -> int:
        return self.frames.shape[1]

    def counter_totals(self) -> dict:
        return {k: int(v) for k, v in zip(self.COUNTER_NAMES, self.counters.sum(0))}

    def lane(self, i: int) -> Trajectory:
        f = self.frames[:, i]
        return Trajectory(
            t=self.t,
            centre=f[:, :2].copy(),
            theta=f[:, 2].copy(),
            length=f[:, 3].copy(),
            contact_steps=f[:, 4].astype(np.int64),
            final_state=self.final_state[i].copy(),
            counters={k: int(v) for k, v in zip(self.COUNTER_NAMES, self.counters[i])},
        )


#: Rod-steps per kernel call when a run is driven in pieces (progress reports between them).
STEPS_PER_CALL = 20_000_000


def simulate_lanes(
    chamber: Chamber,
    model: RodModel,
    duration: float,
    rng: np.random.Generator,
    lanes: int = 1,
    record_interval: float | None = None,
    initial: np.ndarray | None = None,
    noise: np.ndarray | None = None,
    progress=None,
) -> Lanes:
    """Simulate ``lanes`` independent rods together for ``duration`` seconds each.

    Parameters
    ----------
    chamber, model      as :func:`simulate`; the model is validated here
    duration : float    s per rod, a whole multiple of ``model.dt``
    rng : Generator     the only source of randomness: initial states (lane by lane,
                        when ``initial`` is None), then every step's normals for all lanes
    lanes : int         number of rods L (>= 1): a layout choice, part of the run's
                        definition (the draws are interleaved by lane), never taken from
                        the number of cores
    record_interval     s between frames, a whole multiple of dt (default: dt)
    initial : (L, 4)    start states [x, y, theta, l]; default uniform (random_initial_state)
    noise : (L, M, 4)   pre-drawn standard normals per lane instead of ``rng`` (for tests)
    progress            called as progress(steps_done, steps_total) after each kernel call
                        (a run is advanced in calls of about STEPS_PER_CALL rod-steps; the
                        pieces continue the same state and stream, so the result does not
                        depend on them)
    """
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f"rng: got {type(rng).__name__}, allowed: a numpy.random.Generator")
    model.validate()
    if not isinstance(chamber, Chamber):
        raise ValueError(f"chamber: got {type(chamber).__name__}, allowed: a replicate.geometry.Chamber")
    if not (isinstance(lanes, (int, np.integer)) and not isinstance(lanes, bool) and 1 <= lanes <= 1_000_000):
        raise ValueError(f"lanes: got {lanes!r}, allowed: an integer in [1, 1000000]")
    lanes = int(lanes)
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration >= 0):
        raise ValueError(f"duration: got {duration!r}, allowed: a finite time >= 0 s")
    nsteps = _steps(duration, model.dt, "duration")
    record_interval = model.dt if record_interval is None else record_interval
    if not (isinstance(record_interval, (int, float)) and math.isfinite(record_interval) and record_interval > 0):
        raise ValueError(f"record_interval: got {record_interval!r}, allowed: a time > 0 s, a whole multiple of dt")
    every = _steps(record_interval, model.dt, "record_interval")
    if every < 1:
        raise ValueError(f"record_interval: got {record_interval!r}, allowed: a whole multiple >= 1 of dt={model.dt!r} s")
    if initial is None:
        init = np.array([random_initial_state(chamber, model, rng) for _ in range(lanes)])
    else:
        arr = np.asarray(initial, dtype=float)
        if arr.shape != (lanes, 4):
            raise ValueError(f"initial: got shape {arr.shape}, allowed: ({lanes}, 4) states [x, y, theta, l], one per lane")
        init = np.array([_check_initial(chamber, model, row) for row in arr])
    use_noise = noise is not None
    noise_arr = np.ascontiguousarray(noise, dtype=float) if use_noise else np.zeros((lanes, 1, 4))
    if use_noise and (noise_arr.ndim != 3 or noise_arr.shape[0] != lanes or noise_arr.shape[2] != 4):
        raise ValueError(f"noise: got shape {noise_arr.shape}, allowed: ({lanes}, M, 4) standard normals")
    kind, walls, radius, convex = chamber.kernel_args()
    S = np.empty((9, lanes))
    S[:4] = init.T
    S[4] = np.cos(init[:, 2])
    S[5] = np.sin(init[:, 2])
    for i in range(lanes):  # exact distances inside, for the non-convex far-from-wall test
        hx, hy = init[i, 0] + 0.5 * init[i, 3] * S[4, i], init[i, 1] + 0.5 * init[i, 3] * S[5, i]
        tx, ty = init[i, 0] - 0.5 * init[i, 3] * S[4, i], init[i, 1] - 0.5 * init[i, 3] * S[5, i]
        S[6, i] = -outside_distance(hx, hy, kind, walls, radius, convex)
        S[7, i] = -outside_distance(tx, ty, kind, walls, radius, convex)
        S[8, i] = reflex_clearance(tx, ty, hx, hy, walls) if kind != KIND_CIRCLE else 1e300
    nframes = nsteps // every + 1
    out = np.empty((nframes, lanes, 5))
    out[0, :, :4] = init
    out[0, :, 4] = 0.0
    counters = np.zeros((lanes, N_COUNTERS), dtype=np.int64)
    csince = np.zeros(lanes, dtype=np.int64)
    kn = np.zeros(lanes, dtype=np.int64)
    p = model.kernel_params()
    cover = chamber.convex_cover
    # calls of whole frames, about STEPS_PER_CALL rod-steps each; a tail of steps after the last frame at the end
    frames_per_call = max(1, STEPS_PER_CALL // max(1, every * lanes))
    done = 0
    frame = 0
    while done < nsteps:
        n = min(nsteps - done, frames_per_call * every)
        if model.particle == "point":
            frame = _advance_points(S, n, every, frame, p, kind, walls, radius, convex, rng, noise_arr, use_noise, kn, out, counters, csince)
        else:
            frame = _advance_lanes(S, n, every, frame, p, kind, walls, radius, convex, cover, int(model.max_retries), rng, noise_arr, use_noise,
                                   kn, out, counters, csince)
        done += n
        if progress is not None:
            progress(done * lanes, nsteps * lanes)
    return Lanes(t=np.arange(nframes) * every * model.dt, frames=out, final_state=np.ascontiguousarray(S[:4].T), counters=counters)


def simulate(
    chamber: Chamber,
    model: RodModel,
    duration: float,
    rng: np.random.Generator,
    record_interval: float | None = None,
    initial: np.ndarray | None = None,
    noise: np.ndarray | None = None,
) -> Trajectory:
    """Simulate one rod for ``duration`` seconds and return the recorded frames.

    The one-lane case of :func:`simulate_lanes` (same kernel, same draws).

    Parameters
    ----------
    chamber : Chamber
    model : RodModel            validated here; ``ValueError`` names the bad parameter
    duration : float            s, a whole multiple of ``model.dt``
    rng : numpy.random.Generator   the only source of randomness (initial state and noise)
    record_interval : float     s between frames, a whole multiple of dt (default: dt)
    initial : [x, y, theta, l]  start state; default uniform (random_initial_state)
    noise : (M, 4) array        pre-drawn standard normals instead of ``rng`` (for tests)
    """
    if initial is not None:
        initial = _check_initial(chamber, model, initial)[None, :]
    if noise is not None:
        noise = np.asarray(noise, dtype=float)
        if noise.ndim != 2 or noise.shape[1] != 4:
            raise ValueError(f"noise: got shape {noise.shape}, allowed: (M, 4) standard normals")
        noise = noise[None]
    return simulate_lanes(chamber, model, duration, rng, 1, record_interval, initial, noise).lane(0)


def step_once(chamber: Chamber, model: RodModel, state, z) -> tuple[np.ndarray, int]:
    """One attempt from ``state`` with standard normals ``z`` (4,), via the kernel: (new state, status)."""
    kind, walls, radius, convex = chamber.kernel_args()
    x0, y0, th0, l0 = (float(v) for v in state)
    x, y, th, l, _, _, status, _ = _attempt(
        x0, y0, th0, l0, math.cos(th0), math.sin(th0), *[float(v) for v in z], model.kernel_params(), kind, walls, radius, convex
    )
    return np.array([x, y, th, l]), int(status)
