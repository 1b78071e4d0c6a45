"""replicate.trapping and the apex hexagons (issue 28): each statistic on data whose answer is known."""
import math

import numpy as np
import pytest

from replicate import geometry, trapping


@pytest.mark.parametrize("alpha", [61.0, 90.0, 92.5, 95.0, 100.0, 105.0, 108.0, 119.0])
def test_apex_hexagon_has_one_corner_of_alpha_and_five_wider_ones(alpha):
    v = geometry.apex_hexagon_vertices(alpha, 40.0)
    ch = geometry.polygon(v)
    ang = np.sort(np.degrees(geometry.interior_angles(ch)))
    assert ang[0] == pytest.approx(alpha, abs=1e-9)
    assert ang[1:] == pytest.approx(np.full(5, (720.0 - alpha) / 5), abs=1e-9) and ang[1] > 120.0
    apex = np.argmin(np.hypot(*ch.vertices.T))  # the apex sits at the origin
    sides = np.hypot(*(np.roll(ch.vertices, -1, 0) - ch.vertices).T)
    assert sides[apex] == pytest.approx(40.0) and sides[apex - 1] == pytest.approx(40.0)
    assert ch.convex and ch.area > 0


@pytest.mark.parametrize("alpha", [60.0, 120.0, 135.0])
def test_apex_hexagon_refuses_angles_it_cannot_make(alpha):
    with pytest.raises(ValueError, match="allowed: 60 < alpha < 120"):
        geometry.apex_hexagon_vertices(alpha)


def test_at_corner_keeps_one_corners_stays_and_reindexes_their_samples():
    a = {
        "stay_tau": np.array([1.0, 2.0, 3.0, 4.0]),
        "stay_corner": np.array([0, 1, 0, 1]),
        "stay_t0": np.array([0.0, 5.0, 10.0, 15.0]),
        "psic_value": np.array([0.1, 0.2, 0.3, 0.4, 0.5]),
        "psic_stay": np.array([0, 1, 1, 2, 3]),
        "censored": np.array([2]),
    }
    out = trapping.at_corner(a, 1)
    assert out["stay_tau"].tolist() == [2.0, 4.0] and out["stay_t0"].tolist() == [5.0, 15.0]
    assert out["psic_value"].tolist() == [0.2, 0.3, 0.5] and out["psic_stay"].tolist() == [0, 0, 1]
    assert out["censored"].tolist() == [2]


def test_trapped_share_and_its_wilson_interval():
    e = trapping.trapped_share(np.array([1.0, 40.0, 35.0, 2.0]), 35.0)
    assert e.value == 0.5 and e.n == 4 and e.ci_low < 0.5 < e.ci_high
    assert math.isnan(trapping.trapped_share(np.zeros(0), 35.0).value)


def test_transition_width_of_a_straight_fall_and_of_a_step():
    a = [90.0, 95.0, 100.0, 105.0, 108.0]
    line = trapping.transition_width(a, np.log(10.0) * (1 - (np.array(a) - 90) / 18), [0.01] * 5)
    assert line.value == pytest.approx(0.6 * 18, abs=1e-9)  # 20 % to 80 % of a linear fall over 18 deg
    step = trapping.transition_width(a, [3.0, 2.9, 0.1, 0.05, 0.0], [0.01] * 5)
    assert step.value < 5.0 and step.ci_high <= 5.0 + 1e-9  # the whole fall between 95 and 100 deg
    flat = trapping.transition_width(a, [1.0, 1.01, 0.99, 1.0, 1.0], [0.05] * 5)
    assert math.isnan(flat.value) and "no step" in flat.method


def test_escape_rate_recovers_an_exponential_rate_under_censoring_and_its_ci_covers():
    rng = np.random.default_rng(11)
    lam, duration = 1e-3, 1500.0
    hits = 0
    for _ in range(200):
        t = rng.exponential(1 / lam, 256)
        t[t > duration] = np.nan
        res = trapping.escape_rate(t, duration)
        hits += res["rate"].ci_low <= lam <= res["rate"].ci_high
        assert res["mean"].ci_low <= 1 / res["rate"].value <= res["mean"].ci_high
    assert 0.90 <= hits / 200 <= 0.99  # a 95 % interval (binomial sd of the coverage: 1.5 %)
    km_t, km_s = res["km_t"], res["km_s"]
    assert np.all(np.diff(km_s) <= 0) and km_t.max() <= duration


def test_escape_rate_with_no_escape_has_an_upper_bound_only():
    res = trapping.escape_rate(np.full(100, np.nan), 300.0)
    assert res["rate"].value == 0.0 and res["rate"].ci_low == 0.0
    assert res["rate"].ci_high == pytest.approx(-math.log(0.025) / (100 * 300.0), rel=1e-6)  # chi^2(2)/2 = -ln p
    assert math.isnan(res["mean"].value)


def test_arrival_explained_is_one_when_only_the_arrivals_change_and_zero_when_they_do_not():
    ref = {"n_in": 4000, "k_in": 2000, "n_out": 4000, "k_out": 200}
    only_arrivals = {"n_in": 400, "k_in": 200, "n_out": 7600, "k_out": 380}
    e = trapping.arrival_explained(ref, only_arrivals, seed=1)
    assert e.value == pytest.approx(1.0, abs=0.03) and e.ci_low < 1.0 < e.ci_high
    same_arrivals = {"n_in": 4000, "k_in": 200, "n_out": 4000, "k_out": 20}
    e = trapping.arrival_explained(ref, same_arrivals, seed=1)
    assert e.value == pytest.approx(0.0, abs=0.03)
    no_fall = trapping.arrival_explained(ref, ref, seed=1)
    assert math.isnan(no_fall.value) and "no fall" in no_fall.method


def test_vertex_heading_diffusion_of_free_rotation_is_d_r():
    rng = np.random.default_rng(3)
    D_r, dt, n = 0.05, 0.1, 200_000
    t = np.arange(n) * dt
    theta = np.cumsum(rng.normal(0.0, math.sqrt(2 * D_r * dt), n))
    head = np.zeros((n, 2))
    head[n // 2 :, 0] = 5.0  # the second half away from the vertex: not counted
    d2, step = trapping.vertex_heading_diffusion(t, theta, head, np.zeros(2), 0.5)
    assert len(d2) == n // 2 - 1
    assert np.mean(d2 / (2 * step)) == pytest.approx(D_r, rel=0.02)
