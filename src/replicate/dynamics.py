"""Overdamped self-propelled rod (SPR) in a chamber: the paper's simulation model.

Model (paper Sec. "Rod Dynamics with Translational and Rotational Diffusion",
Eqs. for r-dot and theta-dot; Sec. "Length fluctuations"), Euler-Maruyama with
time step dt, rod centre r, orientation theta (head = r + l/2 e, e = (cos, sin)):

    dr     = v_r e dt + sqrt(2 D_t dt) (e eta_par + e_perp eta_perp)
    dtheta = sqrt(2 D_r dt) xi
    dl     = sqrt(2 D_l dt) zeta,   l kept in [l_min, l_max] by reflection

with independent standard normals eta_par, eta_perp, xi, zeta.  D_t = D_r l_r^2/4
(Sec. simmodel) unless given; with ``dt_follows_length`` it is D_r l(t)^2/4.

Boundary rule (Sec. simmodel, "if the head end of the rod extends beyond the
confinement, the velocity component normal to the boundary, at the head-end, is
set to zero ... If the tail end of the rod extends beyond the confinement, the
time step is rejected and repeated"), realised as the kinematic model of Sec.
"Kinematic model of boundary alignment": the head's remaining motion is a
translation of the centre along the axis plus a rotation about the centre with
lever arm l/2 (Eq. vs), which gives dpsi_b/dt = (v_r/l_r) sin 2 psi_b and
v_c_par = v_r sin^3 psi_b (Eq. v_c).  At a concave corner the nearest boundary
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

All three coincide to first order in dt without noise.  Any second-order residual
penetration left by the linearised rotation is removed by repeating the
``slide_excess`` correction (it converges quadratically), with the exact
``project`` placement as a last resort, so the head is never outside the chamber.

Tail rule (REPLICATION.md, open item 6): a step whose tail ends outside is
redrawn with fresh noise, at most ``max_retries`` times; if every try fails the
rod stays where it is for that step.  Both are counted and reported.

Units: mm, s, rad.  The kernels do arithmetic only; validation, seeding and
allocation live in :func:`simulate`.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np
from numba import njit

from .geometry import ON_WALL_TOL, Chamber, nearest_boundary_point, outside_distance

SLIDING = {"slide_excess": 0, "slide_all": 1, "project": 2}

#: Repetitions of the second-order residual correction before the exact placement.
MAX_FIXUPS = 8

# indices into the float parameter vector handed to the kernel
P_VDT, P_SR, P_ST, P_SL, P_DL, P_LMIN, P_LMAX, P_SLIDING, P_FOLLOW, P_LR = range(10)
N_PARAMS = 10

#: A wall check is skipped only when the end is certainly farther than this (mm) inside.
SAFE_MARGIN = 1e-9
# counters returned by the kernel
C_STEPS, C_CONTACT, C_REJECT, C_FAIL, C_EXACT = range(5)
N_COUNTERS = 5

STATUS_FREE, STATUS_CONTACT, STATUS_TAIL_OUT = 0, 1, -1


@dataclass(frozen=True)
class RodModel:
    """Parameters of the SPR model, in the paper's units.

    v_r   propulsion speed (mm/s)                       paper: 1.74 mm/s (Eq. linear_eqn fit)
    l_r   rod length (mm), mean end-to-end length l_e   paper: 15 mm
    D_r   rotational diffusion (1/s);  Pe = v_r/(D_r l_r) (Sec. simmodel)
    D_t   translational diffusion (mm^2/s); None -> D_r l_r^2/4 (Sec. simmodel)
    D_l   length diffusion (mm^2/s)                     paper: 0 or 3.6 (Sec. lenfluc)
    l_min, l_max   length bounds (mm); None -> 0.5 l_r, 1.5 l_r (main text; SI: 10, 20)
    dt    time step (s), not stated in the paper
    sliding        head-sliding realisation, see module docstring
    dt_follows_length   D_t = D_r l(t)^2/4 with the fluctuating length
    max_retries    redraws of a step whose tail would leave the chamber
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

    @classmethod
    def from_peclet(cls, Pe: float, v_r: float = 1.74, l_r: float = 15.0, **kw) -> "RodModel":
        """D_r from the rotational Peclet number Pe = v_r / (D_r l_r) (Sec. simmodel)."""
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
        return p


def peclet(v_r: float, D_r: float, l_r: float) -> float:
    """Rotational Peclet number Pe = v_r / (D_r l_r) (Sec. simmodel)."""
    return v_r / (D_r * l_r)


def translational_diffusion(D_r: float, l_r: float) -> float:
    """D_t = D_r l_r^2 / 4 (Sec. simmodel, after Baskaran & Marchetti)."""
    return 0.25 * D_r * l_r * l_r


# ====================================================================== kernels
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


@njit(cache=True)
def _rotate(c, s, d):
    """(cos, sin) of theta + d from those of theta: a rotation by d.

    For |d| < 0.25 rad, sin d and cos d from their Taylor series to order 12
    (truncation < 3e-18, below double round-off) instead of libm calls, then one
    Newton step back onto the unit circle.  Theta itself is carried alongside and
    is the master copy: every head-rule step recomputes cos/sin from it.
    """
    if d < 0.25 and d > -0.25:
        d2 = d * d
        cd = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0 * (1.0 - d2 / 56.0 * (1.0 - d2 / 90.0 * (1.0 - d2 / 132.0)))))
        sd = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0 * (1.0 - d2 / 72.0 * (1.0 - d2 / 110.0 * (1.0 - d2 / 156.0))))))
    else:
        cd = math.cos(d)
        sd = math.sin(d)
    c1 = c * cd - s * sd
    s1 = s * cd + c * sd
    f = 1.5 - 0.5 * (c1 * c1 + s1 * s1)
    return c1 * f, s1 * f


@njit(cache=True)
def _free_step(x, y, th, l, c, s, z0, z1, z2, z3, p):
    """The unconstrained Euler-Maruyama step (Sec. simmodel; Sec. lenfluc for l).

    Returns the proposed (x, y, theta, l, cos, sin) and ``reach``, an upper bound
    on how far the head or the tail moved (used to skip wall checks far from walls).
    """
    l1 = l
    if p[P_DL] > 0.0:
        l1 = _reflect_length(l + p[P_SL] * z3, p[P_LMIN], p[P_LMAX])
    st = p[P_ST]
    if p[P_FOLLOW] > 0.0:
        st = p[P_ST] * (l / p[P_LR])  # sqrt(2 D_r l^2/4 dt)
    vdt = p[P_VDT]
    x1 = x + vdt * c + st * (c * z0 - s * z1)
    y1 = y + vdt * s + st * (s * z0 + c * z1)
    d = p[P_SR] * z2
    th1 = th + d
    c1, s1 = _rotate(c, s, d)
    reach = abs(vdt) + st * (abs(z0) + abs(z1)) + 0.5 * l1 * abs(d) + 0.5 * abs(l1 - l)
    return x1, y1, th1, l1, c1, s1, reach


@njit(cache=True)
def _slide_correction(x, y, th, l, c, s, cx, cy):
    """Realise a head displacement (cx, cy) as an axial translation plus a rotation about the centre.

    Kinematic model (Eq. vs): the part along the axis e = (c, s) moves the centre
    along e, the part perpendicular to it rotates the rod with lever arm l/2.
    Returns (x, y, theta, cos, sin) after the correction.
    """
    a = cx * c + cy * s  # along the axis
    b = -cx * s + cy * c  # perpendicular to the axis
    d = b / (0.5 * l)
    c1, s1 = _rotate(c, s, d)
    return x + a * c, y + a * s, th + d, c1, s1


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


@njit(cache=True)
def _head_rule(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, hx, hy, p, kind, walls, radius, convex):
    """The head would leave the chamber: apply the sliding rule (module docstring).

    (x, y, th, l, c, s) is the state before the step, (x1, y1, th1, l1, c1, s1) the
    free proposal whose head (hx, hy) is outside.  Returns (x, y, theta, cos, sin, exact).
    """
    qx, qy = nearest_boundary_point(hx, hy, kind, walls, radius)
    mode = int(p[P_SLIDING])
    if mode == 0:  # slide_excess: remove the escaping part only
        x1, y1, th1, c1, s1 = _slide_correction(x1, y1, th1, l1, c1, s1, qx - hx, qy - hy)
    elif mode == 1:  # slide_all: the constrained head motion from the old state
        # the length change moves the head by (l1 - l)/2 along the old axis by itself
        x1, y1, th1, c1, s1 = _slide_correction(x, y, th, l1, c, s, qx - (x + 0.5 * l1 * c), qy - (y + 0.5 * l1 * s))
    else:  # project
        x1, y1, th1, c1, s1 = _place_on(x1, y1, th1, l1, qx, qy)
    # second-order residual: repeat the minimal correction, then place exactly
    exact = 0
    for it in range(MAX_FIXUPS + 1):
        hx = x1 + 0.5 * l1 * c1
        hy = y1 + 0.5 * l1 * s1
        if outside_distance(hx, hy, kind, walls, radius, convex) <= ON_WALL_TOL:
            break
        qx, qy = nearest_boundary_point(hx, hy, kind, walls, radius)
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
    rule applied, -1 tail outside (the caller redraws; the state is unchanged).
    ``_advance`` does the same with the far-from-wall checks skipped.
    """
    x1, y1, th1, l1, c1, s1, reach = _free_step(x, y, th, l, c, s, z0, z1, z2, z3, p)
    status = STATUS_FREE
    exact = 0
    hx = x1 + 0.5 * l1 * c1
    hy = y1 + 0.5 * l1 * s1
    if outside_distance(hx, hy, kind, walls, radius, convex) > ON_WALL_TOL:
        status = STATUS_CONTACT
        x1, y1, th1, c1, s1, exact = _head_rule(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, hx, hy, p, kind, walls, radius, convex)
    if outside_distance(x1 - 0.5 * l1 * c1, y1 - 0.5 * l1 * s1, kind, walls, radius, convex) > ON_WALL_TOL:
        return x, y, th, l, c, s, STATUS_TAIL_OUT, 0
    return x1, y1, th1, l1, c1, s1, status, exact


@njit(cache=True)
def _advance(state, nsteps, record_every, p, kind, walls, radius, convex, max_retries, rng, noise, use_noise, out, counters):
    """Run ``nsteps`` steps from ``state`` = [x, y, theta, l], recording every ``record_every`` steps.

    Noise comes from ``rng`` (standard normals, 3 per try, 4 with length
    fluctuations) unless ``use_noise``: then rows of ``noise`` are consumed in
    order (tests feed the same draws to a plain reference).  ``out`` rows are
    (x, y, theta, l, contact_steps_since_last_frame); row 0 is the initial state.

    Same arithmetic as repeated ``_attempt``; the only difference is that a wall
    check is skipped when a lower bound on the end's distance to the boundary
    (its last exact distance minus the bound ``reach`` on its motion since, the
    distance being 1-Lipschitz) exceeds ``SAFE_MARGIN``: such an end is inside.
    """
    x = state[0]
    y = state[1]
    th = state[2]
    l = state[3]
    with_len = p[P_DL] > 0.0
    c = math.cos(th)
    s = math.sin(th)
    mh = -outside_distance(x + 0.5 * l * c, y + 0.5 * l * s, kind, walls, radius, convex)
    mt = -outside_distance(x - 0.5 * l * c, y - 0.5 * l * s, kind, walls, radius, convex)
    k = 0
    frame = 0
    next_frame = record_every
    out[0, 0] = x
    out[0, 1] = y
    out[0, 2] = th
    out[0, 3] = l
    out[0, 4] = 0.0
    contact_since = 0
    for step in range(nsteps):
        tries = 0
        while True:
            if use_noise:
                if k >= noise.shape[0]:
                    raise ValueError("noise: fewer rows than the run consumes")
                z0 = noise[k, 0]
                z1 = noise[k, 1]
                z2 = noise[k, 2]
                z3 = noise[k, 3]
                k += 1
            else:
                z0 = rng.standard_normal()
                z1 = rng.standard_normal()
                z2 = rng.standard_normal()
                z3 = rng.standard_normal() if with_len else 0.0
            x1, y1, th1, l1, c1, s1, reach = _free_step(x, y, th, l, c, s, z0, z1, z2, z3, p)
            status = STATUS_FREE
            exact = 0
            if mh - reach > SAFE_MARGIN:
                mh1 = mh - reach
            else:
                hx = x1 + 0.5 * l1 * c1
                hy = y1 + 0.5 * l1 * s1
                od = outside_distance(hx, hy, kind, walls, radius, convex)
                if od > ON_WALL_TOL:
                    status = STATUS_CONTACT
                    x1, y1, th1, c1, s1, exact = _head_rule(x, y, th, l, c, s, x1, y1, th1, l1, c1, s1, hx, hy, p, kind, walls, radius, convex)
                    mh1 = 0.0  # the head is on the wall (or inside it): distance >= 0
                else:
                    mh1 = -od
            if status == STATUS_FREE and mt - reach > SAFE_MARGIN:
                mt1 = mt - reach
            else:
                od = outside_distance(x1 - 0.5 * l1 * c1, y1 - 0.5 * l1 * s1, kind, walls, radius, convex)
                if od > ON_WALL_TOL:
                    status = STATUS_TAIL_OUT
                mt1 = -od
            if status != STATUS_TAIL_OUT:
                break
            counters[C_REJECT] += 1
            tries += 1
            if tries > max_retries:
                break
        if status == STATUS_TAIL_OUT:
            counters[C_FAIL] += 1  # every redraw failed: the rod stays for this step
        else:
            x = x1
            y = y1
            th = th1
            l = l1
            c = c1
            s = s1
            mh = mh1
            mt = mt1
            if status == STATUS_CONTACT:
                counters[C_CONTACT] += 1
                contact_since += 1
                counters[C_EXACT] += exact
        if step + 1 == next_frame:
            next_frame += record_every
            frame += 1
            out[frame, 0] = x
            out[frame, 1] = y
            out[frame, 2] = th
            out[frame, 3] = l
            out[frame, 4] = contact_since
            contact_since = 0
    counters[C_STEPS] += nsteps
    state[0] = x
    state[1] = y
    state[2] = th
    state[3] = l
    return k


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
    """Uniform centre in the bounding box and uniform angle, redrawn until head and tail are inside."""
    x0, y0, x1, y1 = chamber.bounding_box
    half = 0.5 * model.l_r
    for _ in range(max_tries):
        cx = rng.uniform(x0, x1)
        cy = rng.uniform(y0, y1)
        th = rng.uniform(-np.pi, np.pi)
        e = np.array([np.cos(th), np.sin(th)])
        ends = np.array([[cx, cy] + half * e, [cx, cy] - half * e])
        if np.all(chamber.contains(ends, tol=0.0)):
            return np.array([cx, cy, th, model.l_r])
    raise ValueError(
        f"l_r: got {model.l_r!r} mm, a rod of this length cannot be placed in chamber {chamber.name!r} "
        f"(no placement with both ends inside in {max_tries} uniform tries)"
    )


def simulate(
    chamber: Chamber,
    model: RodModel,
    duration: float,
    rng: np.random.Generator,
    record_interval: float | None = None,
    initial: np.ndarray | None = None,
    noise: np.ndarray | None = None,
) -> Trajectory:
    """Simulate the SPR model for ``duration`` seconds and return the recorded frames.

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
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f"rng: got {type(rng).__name__}, allowed: a numpy.random.Generator")
    model.validate()
    if not isinstance(chamber, Chamber):
        raise ValueError(f"chamber: got {type(chamber).__name__}, allowed: a replicate.geometry.Chamber")
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration >= 0):
        raise ValueError(f"duration: got {duration!r}, allowed: a finite time >= 0 s")
    nsteps = _steps(duration, model.dt, "duration")
    record_interval = model.dt if record_interval is None else record_interval
    if not (isinstance(record_interval, (int, float)) and record_interval > 0):
        raise ValueError(f"record_interval: got {record_interval!r}, allowed: a time > 0 s, a whole multiple of dt")
    every = _steps(record_interval, model.dt, "record_interval")
    if every < 1:
        raise ValueError(f"record_interval: got {record_interval!r}, allowed: a whole multiple >= 1 of dt={model.dt!r} s")
    if initial is None:
        state = random_initial_state(chamber, model, rng)
    else:
        state = np.array(initial, dtype=float).copy()
        if state.shape != (4,) or not np.all(np.isfinite(state)):
            raise ValueError(f"initial: got {initial!r}, allowed: finite [x, y, theta, l]")
        lo, hi = model.bounds
        if not lo <= state[3] <= hi:
            raise ValueError(f"initial: length {state[3]!r} mm outside [l_min, l_max] = [{lo}, {hi}] mm")
        e = np.array([np.cos(state[2]), np.sin(state[2])])
        ends = np.array([state[:2] + 0.5 * state[3] * e, state[:2] - 0.5 * state[3] * e])
        if not np.all(chamber.contains(ends)):
            raise ValueError(f"initial: got {initial!r}, allowed: a rod with head and tail inside chamber {chamber.name!r}")
    use_noise = noise is not None
    noise_arr = np.ascontiguousarray(noise, dtype=float) if use_noise else np.zeros((1, 4))
    if use_noise and (noise_arr.ndim != 2 or noise_arr.shape[1] != 4):
        raise ValueError(f"noise: got shape {noise_arr.shape}, allowed: (M, 4) standard normals")
    nframes = nsteps // every + 1
    out = np.empty((nframes, 5))
    counters = np.zeros(N_COUNTERS, dtype=np.int64)
    kind, walls, radius, convex = chamber.kernel_args()
    _advance(state, nsteps, every, model.kernel_params(), kind, walls, radius, convex, int(model.max_retries), rng, noise_arr, use_noise, out, counters)
    return Trajectory(
        t=np.arange(nframes) * every * model.dt,
        centre=out[:, :2].copy(),
        theta=out[:, 2].copy(),
        length=out[:, 3].copy(),
        contact_steps=out[:, 4].astype(np.int64),
        final_state=state,
        counters={
            "steps": int(counters[C_STEPS]),
            "contact_steps": int(counters[C_CONTACT]),
            "tail_rejections": int(counters[C_REJECT]),
            "tail_failures": int(counters[C_FAIL]),
            "exact_placements": int(counters[C_EXACT]),
        },
    )


def step_once(chamber: Chamber, model: RodModel, state, z) -> tuple[np.ndarray, int]:
    """One attempt from ``state`` with standard normals ``z`` (4,), via the kernel: (new state, status)."""
    kind, walls, radius, convex = chamber.kernel_args()
    x0, y0, th0, l0 = (float(v) for v in state)
    x, y, th, l, _, _, status, _ = _attempt(
        x0, y0, th0, l0, math.cos(th0), math.sin(th0), *[float(v) for v in z], model.kernel_params(), kind, walls, radius, convex
    )
    return np.array([x, y, th, l]), int(status)
