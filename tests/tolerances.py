"""Thresholds the engine tests share, each with its reason (one place, as STYLE.md asks)."""

#: Issue 2, item 1/2: noise-free flat wall and circle follow the kinematic model within this (rad) at dt = 0.01 s.
KINEMATIC_ANGLE_TOL = 2e-3
#: Issue 2, item 2: the noise-free circle converges to psi_o = acos(l_r/2R) within this (rad).
FIXED_POINT_TOL = 1e-4
#: Issue 24, item 1: at dt = 0.005 s the noise-free circle's fixed point holds within this (rad) under
#: every sliding realisation, wall rule and corner normal (measured: 4.5e-7 at most, R = 12 and 20 mm).
FIXED_POINT_RULES_TOL = 1e-6
#: A first-order scheme: dividing dt by 10 must divide the error by >= 10; 5 % slack for the
#: not-yet-asymptotic part of the error (measured ratio 10.0 on the flat wall).
FIRST_ORDER_SLACK = 1.05
#: Kernel vs plain reference on the same draws.
REFERENCE_TOL = 1e-12
#: Invariants: head/tail never outside the chamber by more than this (mm).
OUTSIDE_TOL = 1e-9
#: Free-space statistics must match analytic forms within this many standard errors.  With
#: fixed seeds the test is deterministic; for a fresh seed the two-sided normal probability
#: of a false failure per compared point is 0.27 %.
N_SE = 3.0
