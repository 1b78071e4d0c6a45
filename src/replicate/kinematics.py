"""The paper's analytic kinematic model of boundary alignment (noise-free rigid rod).

Sec. "Kinematic model of boundary alignment":

* Eq. (2):        dpsi_b/dt = v_h_par cos(psi_b) / (l_r/2),  v_h_par = v_r sin(psi_b)
                   => dpsi_b/dt = (v_r/l_r) sin(2 psi_b)         (flat wall)
* closed form:     psi_b(t) = atan(tan(psi_b(0)) exp(2 v_r t / l_r))
* Eq. (5):      psi_b(s) = asin((K e^{4(s-s0)/l_r} - 1) / (K e^{4(s-s0)/l_r} + 1)),
                   K = (1 + sin psi_b(0)) / (1 - sin psi_b(0))
* Eq. (6):       v_c_par = v_r sin^3(psi_b);  Eq. (1): v_h_par = v_h sin(psi_b)
* Eq. (7):      dpsi_b/dt = (v_r/l_r) sin(2 psi_b) - (v_r/R) sin(psi_b)   (circle)
* Eq. (8): psi_o = acos(l_r / (2R))

Angles in rad, lengths in mm, times in s.  psi_b >= 0 is the counter-clockwise
branch; the clockwise branch is -psi_b(-(s - s0)) by the pi-rotation symmetry the
paper uses for Fig. 3(b).
"""
from __future__ import annotations

import numpy as np


def psi_b_of_s(s, psi0: float, l_r: float = 15.0, s0: float = 0.0):
    """Eq. (5): boundary angle psi_b (rad) at head position s (mm) along a flat wall."""
    K = (1.0 + np.sin(psi0)) / (1.0 - np.sin(psi0))
    E = K * np.exp(4.0 * (np.asarray(s, dtype=float) - s0) / l_r)
    return np.arcsin((E - 1.0) / (E + 1.0))


def psi_b_of_t(t, psi0: float, v_r: float = 1.74, l_r: float = 15.0):
    """Closed-form flat-wall solution psi_b(t) = atan(tan psi_b(0) exp(2 v_r t / l_r))."""
    return np.arctan(np.tan(psi0) * np.exp(2.0 * v_r * np.asarray(t, dtype=float) / l_r))


def dpsi_dt_flat(psi, v_r: float = 1.74, l_r: float = 15.0):
    """Flat-wall rate (v_r/l_r) sin 2 psi_b (from Eq. (2))."""
    return v_r / l_r * np.sin(2.0 * np.asarray(psi))


def dpsi_dt_circle(psi, v_r: float, l_r: float, R: float):
    """Eq. (7): rate of psi_b inside a circle of radius R."""
    psi = np.asarray(psi)
    return v_r / l_r * np.sin(2.0 * psi) - v_r / R * np.sin(psi)


def psi_b_circle(
    t, psi0: float, v_r: float = 1.74, l_r: float = 15.0, R: float = 20.0, rtol: float = 1e-10, atol: float = 1e-12
):
    """Eq. (7) integrated with scipy.integrate.solve_ivp (DOP853) at times ``t`` (s)."""
    from scipy.integrate import solve_ivp

    t = np.asarray(t, dtype=float)
    sol = solve_ivp(
        lambda _t, y: dpsi_dt_circle(y, v_r, l_r, R),
        (0.0, float(t.max()) if t.size else 0.0),
        [psi0],
        t_eval=t,
        method="DOP853",
        rtol=rtol,
        atol=atol,
    )
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed for Eq. (7): {sol.message}")
    return sol.y[0]


def stable_angle(R, l_r: float = 15.0):
    """Eq. (8): psi_o = acos(l_r / 2R) (rad); NaN where l_r > 2R (no fixed point)."""
    x = l_r / (2.0 * np.asarray(R, dtype=float))
    with np.errstate(invalid="ignore"):
        return np.where(x <= 1.0, np.arccos(np.minimum(x, 1.0)), np.nan)


def v_c_parallel(psi, v_r: float = 1.74):
    """Eq. (6): centre speed along the wall, v_r sin^3 psi_b (mm/s)."""
    return v_r * np.sin(np.asarray(psi)) ** 3


def v_h_parallel(psi, v_h: float = 1.74):
    """Eq. (1): head speed along the wall, v_h sin psi_b (mm/s)."""
    return v_h * np.sin(np.asarray(psi))


def envelope_offset(psi_b, s, side, l_r):
    """For boundary samples: (distance travelled from the corner behind, Eq. (5) bound - |psi_b|).

    CCW samples (psi_b >= 0) have travelled s' = mod(s, l) from the corner behind them,
    CW samples l - mod(s, l) (the pi-rotation symmetry of Fig. 3(b)).  The kinematic
    curve is Eq. (5) with psi_b(0) = 0.01 rad from s' = 0, as the paper draws it.
    """
    sm = np.mod(s, side)
    sp = np.where(psi_b >= 0, sm, side - sm)
    return sp, psi_b_of_s(sp, 0.01, l_r) - np.abs(psi_b)
