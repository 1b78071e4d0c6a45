"""The rod model and its parameters: the choices it is built from (sliding realisation, wall rule,
corner normal, body rule, particle), :class:`RodModel`, the float vector the kernels read (``P_*``)
and the counters they return (``C_*``); the package docstring (:mod:`replicate.dynamics`) states
the model.  Units: mm, s, rad.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np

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

#: How the head rule's linearised correction (an axial shift plus a rotation with lever arm l/2,
#: Eq. (2)) is realised (the paper says nothing): ``exact`` repeats it until the head is at
#: the rule's target (the literal rule) or on the wall (a head still beyond it), ``single_correction``
#: applies it once and removes a part of the head still beyond the wall by translating the rod onto
#: the nearest boundary point.  The two differ by the correction's second-order residual, of order
#: (removed displacement)^2 / l: nothing at dt = 0.005 s, a sizeable part of d_c at v_r dt ~ 0.1 l_r.
REALISATIONS = {"exact": 0, "single_correction": 1}

#: Repetitions of the second-order residual correction before the exact placement.
MAX_FIXUPS = 8

# indices into the float parameter vector handed to the kernel
P_VDT, P_SR, P_ST, P_SL, P_DL, P_LMIN, P_LMAX, P_SLIDING, P_FOLLOW, P_LR, P_WALL, P_BODY, P_CORNER, P_REAL = range(14)
N_PARAMS = 14

#: rows of the lane kernel's state S (N_STATE, L) (dynamics.lanes): the centre x, y (mm), the angle theta
#: (rad), the length l (mm), cos and sin of theta, and lower bounds on how far the head and the tail lie
#: inside the walls and the body from the reflex vertices (mm; non-convex chambers only)
S_X, S_Y, S_TH, S_L, S_C, S_S, S_MH, S_MT, S_MB = range(9)
N_STATE = 9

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
    max_retries    redraws of a step whose tail would leave the chamber (or, see body_rule, whose body a wall would
                   cross)
    body_rule      "redraw" (a step whose body a wall would cross is redrawn) or "none" (ends only), module docstring
    particle       "rod" (the paper's model) or "point" (module docstring, "Point mode": no length, no
                   wall-induced turning; give D_t, since D_r l_r^2/4 is the rod's)
    head_rule_realisation  "exact" or "single_correction" (:data:`REALISATIONS`)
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
    head_rule_realisation: str = "exact"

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
        need("head_rule_realisation", self.head_rule_realisation in REALISATIONS, f"one of {sorted(REALISATIONS)}")
        if self.particle == "point":
            need(
                "wall_rule", self.wall_rule == "excess", "'excess' for a point particle (module docstring, Point mode)"
            )
            need("D_l", self.D_l == 0, "0 for a point particle (it has no length)")
        need(
            "max_retries",
            isinstance(self.max_retries, (int, np.integer)) and 0 <= self.max_retries <= 10_000,
            "an integer in [0, 10000]",
        )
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
        p[P_REAL] = REALISATIONS[self.head_rule_realisation]
        return p


def peclet(v_r: float, D_r: float, l_r: float) -> float:
    """Rotational Peclet number Pe = v_r / (D_r l_r) (Sec. IV B)."""
    return v_r / (D_r * l_r)


def translational_diffusion(D_r: float, l_r: float) -> float:
    """D_t = D_r l_r^2 / 4 (Sec. IV B, after Baskaran & Marchetti)."""
    return 0.25 * D_r * l_r * l_r
