"""Noise-free limits of the SPR kernel against the paper's kinematic model."""
import numpy as np
import pytest
from tolerances import FIRST_ORDER_SLACK, FIXED_POINT_RULES_TOL, FIXED_POINT_TOL, KINEMATIC_ANGLE_TOL

from replicate import dynamics, geometry, kinematics

WALL = geometry.square(400.0)  # a wall long enough that the rod aligns before the next corner
VARIANTS = list(dynamics.SLIDING)


def _on_bottom_wall(psi0, x_head=20.0, l=15.0):
    """Rod with its head on the bottom wall y = 0 at incidence psi0 to the outward normal (0, -1), moving CCW (+x)."""
    th = -np.pi / 2 + psi0
    return [x_head - 0.5 * l * np.cos(th), -0.5 * l * np.sin(th), th, l]


def _flat_wall_error(psi0, dt, sliding, T=40.0):
    m = dynamics.RodModel(D_r=0.0, D_t=0.0, dt=dt, sliding=sliding)
    tr = dynamics.simulate(WALL, m, T, np.random.default_rng(0), initial=_on_bottom_wall(psi0), record_interval=0.1)
    psi = np.arctan2(tr.axis[:, 0], -tr.axis[:, 1])  # angle of the axis to the outward normal (0,-1), CCW positive
    pred = kinematics.psi_b_of_s(tr.head[:, 0], psi0, m.l_r, s0=20.0)
    return np.abs(psi - pred).max(), tr, psi


@pytest.mark.parametrize("sliding", VARIANTS)
@pytest.mark.parametrize("psi0", [0.01, 0.3, 0.8, 1.2])
def test_flat_wall_follows_eq_psib_and_converges(psi0, sliding):
    err, _, _ = _flat_wall_error(psi0, 0.01, sliding)
    assert err < KINEMATIC_ANGLE_TOL, f"psi_b(s) off Eq. (5) by {err:.2e} rad at dt=0.01"
    err_fine, _, _ = _flat_wall_error(psi0, 0.001, sliding)
    assert err_fine <= err / 10 * FIRST_ORDER_SLACK, f"error {err:.2e} -> {err_fine:.2e} when dt/10: not first order"


@pytest.mark.parametrize("sliding", VARIANTS)
def test_flat_wall_centre_speed_is_v_sin3(sliding):
    """Eq. (6): the centre moves along the wall at v_r sin^3 psi_b; the head at v_r sin psi_b (Eq. (1))."""
    _, tr, psi = _flat_wall_error(0.3, 0.001, sliding, T=20.0)
    dt_rec = tr.t[1] - tr.t[0]
    vc = np.diff(tr.centre[:, 0]) / dt_rec
    vh = np.diff(tr.head[:, 0]) / dt_rec
    psi_mid = 0.5 * (psi[1:] + psi[:-1])
    # finite-difference over 0.1 s of a smooth curve: O(dt_rec^2 * v * (dpsi/dt)^2) ~ 1e-4 mm/s
    assert np.abs(vc - kinematics.v_c_parallel(psi_mid, 1.74)).max() < 2e-3
    assert np.abs(vh - kinematics.v_h_parallel(psi_mid, 1.74)).max() < 2e-3


def _circle_error(frac, dt, sliding, T=200.0, R=20.0, **rule):
    l = 15.0
    psi_o = float(kinematics.stable_angle(R, l))
    psi0 = frac * psi_o
    th = -np.pi / 2 + psi0  # head at the bottom of the circle, (0, -R)
    init = [-0.5 * l * np.cos(th), -R - 0.5 * l * np.sin(th), th, l]
    m = dynamics.RodModel(D_r=0.0, D_t=0.0, dt=dt, sliding=sliding, v_r=1.74, l_r=l, **rule)
    tr = dynamics.simulate(geometry.circle(R), m, T, np.random.default_rng(0), initial=init, record_interval=0.1)
    n = tr.head / np.hypot(*tr.head.T)[:, None]
    t = np.stack([-n[:, 1], n[:, 0]], -1)
    psi = np.arctan2((tr.axis * t).sum(-1), (tr.axis * n).sum(-1))
    pred = kinematics.psi_b_circle(tr.t, psi0, 1.74, l, R)
    return np.abs(psi - pred).max(), psi[-1] - psi_o


@pytest.mark.parametrize("sliding", VARIANTS)
@pytest.mark.parametrize("frac", [0.25, 0.5])
def test_circle_follows_eq_psit_and_stable_angle(frac, sliding):
    err, final = _circle_error(frac, 0.01, sliding)
    assert err < KINEMATIC_ANGLE_TOL, f"psi_b(t) off Eq. (7) by {err:.2e} rad"
    assert abs(final) < FIXED_POINT_TOL, f"psi_b(200 s) - acos(l_r/2R) = {final:.2e} rad"


@pytest.mark.parametrize("rule", [("excess", "vertex"), ("zero_normal", "vertex"), ("zero_normal", "per_wall")])
@pytest.mark.parametrize("sliding", VARIANTS)
@pytest.mark.parametrize("R", [12.0, 20.0])
def test_circle_fixed_point_under_every_rule(R, sliding, rule):
    """Issue 24: the noise-free circle converges to acos(l_r/2R) within 1e-6 rad at dt = 0.005 s under
    every wall rule and corner normal (the literal rule was 6e-5 off at R = 12 mm, its head drifting
    off the curved wall)."""
    wall_rule, corner = rule
    _, final = _circle_error(0.5, 0.005, sliding, T=300.0, R=R, wall_rule=wall_rule, corner_normal=corner)
    assert abs(final) < FIXED_POINT_RULES_TOL, f"psi_b(300 s) - acos(l_r/2R) = {final:.2e} rad"


def _circle_final_from(init, R=12.0, T=300.0, **kw):
    """psi_b - acos(l_r/2R) after T s of the noise-free circle from ``init``, and the head's final
    distance from the wall (mm, negative inside)."""
    l = 15.0
    m = dynamics.RodModel(D_r=0.0, D_t=0.0, dt=0.005, v_r=1.74, l_r=l, **kw)
    tr = dynamics.simulate(geometry.circle(R), m, T, np.random.default_rng(0), initial=init, record_interval=1.0)
    n = tr.head / np.hypot(*tr.head.T)[:, None]
    t = np.stack([-n[:, 1], n[:, 0]], -1)
    psi = np.arctan2((tr.axis * t).sum(-1), (tr.axis * n).sum(-1))
    return abs(psi[-1]) - float(kinematics.stable_angle(R, l)), float(np.hypot(*tr.head[-1]) - R)


#: rods well inside the R = 12 mm circle (their first contact comes from the interior; drawn once, uniform
#: centres in [-3, 3]^2 and headings, ends 0.5 mm inside)
INTERIOR = ([0.071, 2.703, -2.236, 15.0], [2.692, -1.129, -0.482, 15.0], [1.966, -0.545, 0.312, 15.0])


@pytest.mark.parametrize("realisation", ["exact", "single_correction"])
@pytest.mark.parametrize("sliding", ["slide_excess", "slide_all"])
def test_circle_fixed_point_from_every_start(sliding, realisation):
    """Issue 36: a unique stable angle does not depend on where the rod starts.  Under the excess rule the
    noise-free R = 12 mm circle (l_r = 15 mm, dt = 0.005 s), started on the wall at psi_b(0) = 0.2, 0.5,
    0.8 and 0.95 psi_o or from inside the chamber, ends within 1e-6 rad of acos(l_r/2R) under both
    realisations of the head rule's correction (measured: 1.7e-7 at most)."""
    finals = [_circle_error(f, 0.005, sliding, T=300.0, R=12.0, head_rule_realisation=realisation)[1]
              for f in (0.2, 0.5, 0.8, 0.95)]
    finals += [_circle_final_from(i, sliding=sliding, head_rule_realisation=realisation)[0] for i in INTERIOR]
    assert max(abs(f) for f in finals) < FIXED_POINT_RULES_TOL, [f"{f:.2e}" for f in finals]


@pytest.mark.parametrize("sliding", ["slide_excess", "slide_all"])
def test_the_literal_rule_keeps_the_gap_of_its_first_contact(sliding):
    """Issue 36, what the literal rule (zero_normal) does on the circle.  Started on the wall, the exact
    realisation holds acos(l_r/2R) within 1e-6 rad from every start; the single correction cannot: it
    leaves the head a second-order distance inside its target at every contact, and the literal rule
    keeps that gap (measured 2-5e-5 rad off).  Started inside the chamber, the head keeps the gap it had
    when it first touched the wall, under either realisation, so the rod's final angle depends on its
    start (measured: 1e-3 to 5e-3 mm inside, up to 8e-5 rad off): a property of the rule, not of the code."""
    rule = {"wall_rule": "zero_normal", "corner_normal": "vertex"}
    exact = [_circle_error(f, 0.005, sliding, T=300.0, R=12.0, **rule)[1] for f in (0.2, 0.5, 0.8, 0.95)]
    assert max(abs(f) for f in exact) < FIXED_POINT_RULES_TOL, [f"{f:.2e}" for f in exact]
    single = [_circle_error(f, 0.005, sliding, T=300.0, R=12.0, head_rule_realisation="single_correction",
                            **rule)[1] for f in (0.2, 0.5)]
    assert min(abs(f) for f in single) > 10 * FIXED_POINT_RULES_TOL, [f"{f:.2e}" for f in single]
    inside = [_circle_final_from(i, sliding=sliding, **rule) for i in INTERIOR]
    assert all(gap < -1e-4 for _, gap in inside), inside  # the head stays off the wall
    ends = [f for f, _ in inside]
    assert max(ends) - min(ends) > 10 * FIXED_POINT_RULES_TOL, inside  # start-dependent


@pytest.mark.parametrize("sliding", VARIANTS)
def test_circle_grazing_incidence_first_order(sliding):
    """psi_b(0) = 0.01 psi_o (Fig. 4(d)): the unstable fixed point at 0 amplifies the O(dt) error.

    Measured 2.5e-3 rad (slide_*) / 3.8e-3 rad (project) at dt = 0.01 s, i.e. above 2e-3; so here
    we check the first-order convergence and the 2e-3 bound at dt = 0.001 s.
    """
    err, final = _circle_error(0.01, 0.01, sliding)
    err_fine, final_fine = _circle_error(0.01, 0.001, sliding)
    assert err_fine < KINEMATIC_ANGLE_TOL
    assert err_fine <= err / 10 * FIRST_ORDER_SLACK
    assert abs(final) < FIXED_POINT_TOL and abs(final_fine) < FIXED_POINT_TOL


def test_closed_forms_agree():
    """psi_b(t) closed form and Eq. (5) describe the same motion with ds/dt = v_r sin psi_b."""
    t = np.linspace(0, 20, 2001)
    psi_t = kinematics.psi_b_of_t(t, 0.3)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (np.sin(psi_t[1:]) + np.sin(psi_t[:-1])) * np.diff(t) * 1.74)])
    assert np.allclose(kinematics.psi_b_of_s(s, 0.3), psi_t, atol=1e-5)
    assert kinematics.stable_angle(20.0, 15.0) == pytest.approx(np.arccos(15 / 40))
    assert np.isnan(kinematics.stable_angle(5.0, 15.0))
