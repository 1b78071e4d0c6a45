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

Corner normal (``corner_normal``, under ``zero_normal`` only): at a corner the boundary has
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

Tail rule (docs/model.md): a step whose tail ends outside is
redrawn with fresh noise, at most ``max_retries`` times; if every try fails the
rod stays where it is for that step.  Both are counted and reported.

Body rule (our choice; the paper checks the two ends only): the rod is a rigid
segment, so no wall may cross its body.  In a convex chamber that follows from the ends; at a
convex corner of a non-convex chamber (a reflex vertex: the notch of the L-shape) the body could
otherwise pass through the corner while both ends stay inside.  With ``body_rule="redraw"``
(default) a step whose body a wall would cross (``walls.body_crosses_wall``) is redrawn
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
each, a structure of arrays) from one Generator; ``advance_lanes`` documents how
a step is split into a vectorised free step, a short exact route for the common
head-rule case and the full step (``full_step``) for everything else, all giving
the numbers of ``attempt``, the step rule written out once.  :func:`simulate` is
the one-rod case.

Units: mm, s, rad.  The kernels do arithmetic only; validation, seeding and
allocation live in :func:`simulate_lanes`.
"""
from __future__ import annotations

from . import driver, lanes, model, starts, step
from .driver import Lanes, Trajectory, simulate, simulate_lanes, step_once
from .model import (
    BODY_RULES,
    C_BODY,
    C_CONTACT,
    C_EXACT,
    C_FAIL,
    C_REJECT,
    C_STEPS,
    CORNER_NORMALS,
    MAX_FIXUPS,
    N_COUNTERS,
    N_PARAMS,
    P_BODY,
    P_CORNER,
    P_DL,
    P_FOLLOW,
    P_LMAX,
    P_LMIN,
    P_LR,
    P_SL,
    P_SLIDING,
    P_SR,
    P_ST,
    P_VDT,
    P_WALL,
    PARTICLES,
    SAFE_MARGIN,
    SLIDING,
    STATUS_BODY_OUT,
    STATUS_CONTACT,
    STATUS_FREE,
    STATUS_TAIL_OUT,
    WALL_RULES,
    RodModel,
    peclet,
    translational_diffusion,
)
from .starts import STARTS, random_initial_state, start_states, vertex_state

__all__ = [
    "BODY_RULES",
    "CORNER_NORMALS",
    "C_BODY",
    "C_CONTACT",
    "C_EXACT",
    "C_FAIL",
    "C_REJECT",
    "C_STEPS",
    "Lanes",
    "MAX_FIXUPS",
    "N_COUNTERS",
    "N_PARAMS",
    "PARTICLES",
    "P_BODY",
    "P_CORNER",
    "P_DL",
    "P_FOLLOW",
    "P_LMAX",
    "P_LMIN",
    "P_LR",
    "P_SL",
    "P_SLIDING",
    "P_SR",
    "P_ST",
    "P_VDT",
    "P_WALL",
    "RodModel",
    "SAFE_MARGIN",
    "SLIDING",
    "STARTS",
    "STATUS_BODY_OUT",
    "STATUS_CONTACT",
    "STATUS_FREE",
    "STATUS_TAIL_OUT",
    "Trajectory",
    "WALL_RULES",
    "driver",
    "lanes",
    "model",
    "peclet",
    "random_initial_state",
    "simulate",
    "simulate_lanes",
    "start_states",
    "starts",
    "step",
    "step_once",
    "translational_diffusion",
    "vertex_state",
]
