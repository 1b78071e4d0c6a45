"""Free rod: mean square displacement and orientation correlation against their analytic forms."""
import numpy as np
import pytest
from tolerances import N_SE

from replicate import dynamics, geometry

OPEN = geometry.square(1e6)  # walls ~5e5 mm away: never reached
N_RODS = 400
TIMES = np.array([1.0, 5.0, 10.0, 20.0])


def msd_abp(t, v, D_t, D_r):
    """Active Brownian particle: <dr^2> = 4 D_t t + 2 v^2/D_r^2 (D_r t - 1 + exp(-D_r t))."""
    return 4 * D_t * t + 2 * v**2 / D_r**2 * (D_r * t - 1 + np.exp(-D_r * t))


@pytest.mark.parametrize("Pe", [1.0, 13.0])
def test_msd_and_orientation_correlation(Pe):
    m = dynamics.RodModel.from_peclet(Pe, dt=0.01)
    ss = np.random.SeedSequence(314).spawn(N_RODS)
    dr2 = np.empty((N_RODS, len(TIMES)))
    cos = np.empty((N_RODS, len(TIMES)))
    idx = np.round(TIMES / 1.0).astype(int)
    for i, s in enumerate(ss):
        rng = np.random.default_rng(s)
        init = [5e5, 5e5, rng.uniform(-np.pi, np.pi), m.l_r]
        tr = dynamics.simulate(OPEN, m, TIMES.max(), rng, record_interval=1.0, initial=init)
        d = tr.centre[idx] - tr.centre[0]
        dr2[i] = (d**2).sum(-1)
        cos[i] = np.cos(tr.theta[idx] - tr.theta[0])
    # independent rods: the standard error of each mean is sd/sqrt(N); N_SE from tolerances.py
    for obs, want, what in (
        (dr2, msd_abp(TIMES, m.v_r, m.D_t_value, m.D_r), "MSD"),
        (cos, np.exp(-m.D_r * TIMES), "<cos dtheta>"),
    ):
        mean = obs.mean(0)
        se = obs.std(0, ddof=1) / np.sqrt(N_RODS)
        z = (mean - want) / se
        assert np.all(np.abs(z) < N_SE), f"{what}: z-scores {np.round(z, 2)} at t={TIMES}"


def test_msd_check_can_fail():
    """The same check rejects a wrong D_t (x2), so the test above has power."""
    m = dynamics.RodModel.from_peclet(1.0, dt=0.01)
    rng = np.random.default_rng(5)
    dr2 = []
    for _ in range(N_RODS):
        init = [5e5, 5e5, rng.uniform(-np.pi, np.pi), m.l_r]
        tr = dynamics.simulate(OPEN, m, 20.0, rng, record_interval=20.0, initial=init)
        dr2.append(((tr.centre[-1] - tr.centre[0]) ** 2).sum())
    dr2 = np.array(dr2)
    wrong = msd_abp(20.0, m.v_r, 2 * m.D_t_value, m.D_r)
    assert abs(dr2.mean() - wrong) / (dr2.std(ddof=1) / np.sqrt(N_RODS)) > N_SE
