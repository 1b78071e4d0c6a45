"""Event detection and observables on hand-made inputs with known answers."""
import numpy as np
import pytest

from replicate import analysis, events, geometry, observables

SQ = geometry.square(40.0)


def test_corner_region_crossed_twice():
    # head: outside, enters corner 1 for 3 samples, leaves for 2, enters corner 1 again for 4, leaves
    t = np.arange(14) * 1.0
    corner = np.array([-1, -1, 1, 1, 1, -1, -1, 1, 1, 1, 1, -1, -1, -1])
    st = events.corner_stays(t, corner)
    assert list(st.start) == [2, 7] and list(st.end) == [5, 11]
    np.testing.assert_allclose(st.tau, [3.0, 4.0])
    assert st.censored == 0
    # an exit shorter than 2.5 s does not end a stay under min_exit: one stay 2 -> 11
    st2 = events.corner_stays(t, corner, "min_exit", 2.5)
    assert list(st2.start) == [2] and list(st2.end) == [11]
    np.testing.assert_allclose(st2.tau, [9.0])
    # ... but an exit of >= 2 s does with min_exit_s = 2
    st3 = events.corner_stays(t, corner, "min_exit", 2.0)
    assert len(st3) == 2


def test_stays_at_the_edges_are_censored_and_corners_distinguished():
    t = np.arange(10) * 0.5
    corner = np.array([0, 0, -1, 2, 2, -1, 3, -1, 1, 1])
    st = events.corner_stays(t, corner)
    assert st.censored == 2  # the one running at t = 0 and the one still running at the end
    assert list(st.corner) == [2, 3]
    np.testing.assert_allclose(st.tau, [1.0, 0.5])
    # a move from one corner straight into another ends the first stay
    st = events.corner_stays(np.arange(6.0), np.array([-1, 0, 0, 1, 1, -1]))
    assert list(st.corner) == [0, 1] and list(st.tau) == [2.0, 2.0]


def test_bad_end_rule():
    with pytest.raises(ValueError, match="corner stay end rule: got 'never'"):
        events.corner_stays(np.arange(3.0), np.array([-1, 0, -1]), "never")


def test_boundary_angle_sign_convention():
    head = np.array([[20.0, 0.0], [20.0, 0.0]])
    # pointing down-right into the bottom wall: CCW motion -> positive psi_b
    axis = np.array([[np.sin(0.3), -np.cos(0.3)], [-np.sin(0.3), -np.cos(0.3)]])
    psi, dist, n = observables.boundary_angle(SQ, head, axis)
    np.testing.assert_allclose(psi, [0.3, -0.3])


def test_corner_angle_convention():
    """psi_c at the bottom-right corner (vertex 1, successive wall = the right wall)."""
    k = np.array([1, 1, 1, 1, -1])
    axis = np.array([[1.0, 0.0], [0.0, -1.0], [np.sqrt(0.5), -np.sqrt(0.5)], [0.0, 1.0], [1.0, 0.0]])
    psi = observables.corner_angle(SQ, k, axis)
    # arriving CCW along the bottom wall: 0; arriving CW down the right wall: pi/2;
    # along the bisector: pi/4; escaping up the right wall: < 0; no corner: NaN
    np.testing.assert_allclose(psi[:4], [0.0, np.pi / 2, np.pi / 4, -np.pi / 2], atol=1e-12)
    assert np.isnan(psi[4])


def test_occupancy_area_normalised():
    region = np.array([0] * 50 + [1] * 30 + [2] * 20)
    areas = np.array([50.0, 30.0, 20.0])  # time share equal to area share: uniform
    np.testing.assert_allclose(observables.occupancy(region, areas), [1 / 3] * 3)


def test_sampling_drops_burn_in_and_sums_contacts():
    n = 101
    data = {"t": np.arange(n) * 0.1, "centre": np.zeros((n, 2)), "theta": np.zeros(n), "length": np.full(n, 15.0),
            "contact_steps": np.ones(n, dtype=np.int64)}
    fr = analysis.sample(data, burn_in_s=2.0, sample_interval_s=1.0)
    np.testing.assert_allclose(fr["t"], np.arange(2, 11) * 1.0)
    assert fr["contact_steps"][0] == 10


def test_cluster_bootstrap_counts_clusters_not_samples():
    from replicate import fits

    rng = np.random.default_rng(0)
    # 200 stays, each 50 identical samples of a stay-level value ~ N(1, 0.5): the se of the mean
    # is that of 200 values (0.5/sqrt(200) = 0.035), not of 10000 samples (0.005)
    stay_values = rng.normal(1.0, 0.5, 200)
    values = np.repeat(stay_values, 50)
    clusters = np.repeat(np.arange(200), 50)
    est = fits.cluster_bootstrap(values, clusters, "mean", "rad", "test", seed=1, B=2000)
    assert est.value == pytest.approx(stay_values.mean())
    assert 0.8 * 0.5 / np.sqrt(200) < est.se < 1.2 * 0.5 / np.sqrt(200)
    sd = fits.cluster_bootstrap(values, clusters, "sd", "rad", "test", seed=2, B=500)
    assert sd.value == pytest.approx(values.std(ddof=1))
    assert sd.ci_low < sd.value < sd.ci_high


def test_head_rule_contact_is_flagged_at_the_sample_that_ends_its_interval():
    """A contact in the step ending at t = 1.2 s belongs to the sampling interval (1, 2] s: flagged at
    t = 2.0 with 1 s sampling of 0.1 s frames (it used to be flagged at t = 1.0)."""
    t = np.round(np.arange(0, 50) * 0.1, 10)
    steps = np.zeros(50, int)
    steps[12] = 3  # frame at t = 1.2 s: steps in (1.1, 1.2]
    steps[20] = 1  # frame at t = 2.0 s: still the interval (1, 2]
    steps[21] = 2  # t = 2.1 s: the interval (2, 3]
    data = {
        "t": t,
        "centre": np.zeros((50, 2)),
        "theta": np.zeros(50),
        "length": np.full(50, 15.0),
        "contact_steps": steps,
    }
    out = analysis.sample(data, burn_in_s=0.0, sample_interval_s=1.0)
    assert list(out["t"]) == [0.0, 1.0, 2.0, 3.0, 4.0]
    assert list(out["contact_steps"]) == [0, 0, 4, 2, 0]
    assert list(analysis.sample(data, burn_in_s=2.0, sample_interval_s=1.0)["contact_steps"]) == [
        4,
        2,
        0,
    ]  # t = 2, 3, 4
    assert list(analysis.sample(data, burn_in_s=1.5, sample_interval_s=1.0)["contact_steps"]) == [
        3,
        3,
        0,
        0,
    ]  # t = 1.5 ... 4.5


def test_notch_passages_follow_round_or_leave():
    """observables.notch_passages: a head sliding along the wall y = 20 (from x = 30) to the notch
    (20, 20) and on up the wall x = 20 follows round; one that loses contact there leaves; one
    never in contact makes no passage; a convex chamber has none."""
    L = geometry.l_shape(40.0)
    along = np.column_stack([np.linspace(30.0, 20.2, 50), np.full(50, 19.9)])
    up = np.column_stack([np.full(50, 19.9), np.linspace(19.8, 30.0, 50)])
    path = np.vstack([along, up])
    contact = np.ones(len(path), dtype=bool)
    assert observables.notch_passages(L, path, contact, 3.0) == (1, 1)
    lost = contact.copy()
    lost[np.hypot(path[:, 0] - 20, path[:, 1] - 20) < 1.0] = False
    assert observables.notch_passages(L, path, lost, 3.0) == (1, 0)
    assert observables.notch_passages(L, path, np.zeros(len(path), dtype=bool), 3.0) == (0, 0)
    assert observables.notch_passages(geometry.square(40.0), path, contact, 3.0) == (0, 0)


def _stays_run_by_run(t, corner, rule, min_exit_s):
    """The stay rule written out run by run (the implementation before it was vectorised)."""
    change = np.flatnonzero(np.diff(corner) != 0) + 1
    rs, re = np.concatenate([[0], change]), np.concatenate([change, [len(corner)]])
    lab = corner[rs]
    out, censored, i, n = [], 0, 0, len(rs)
    while i < n:
        if lab[i] < 0:
            i += 1
            continue
        s, c, j = rs[i], lab[i], i
        while (
            rule == "min_exit"
            and j + 2 < n
            and lab[j + 1] < 0
            and lab[j + 2] == c
            and t[re[j + 1]] - t[rs[j + 1]] < min_exit_s - 1e-9
        ):
            j += 2
        e = re[j]
        if s == 0 or e >= len(corner):
            censored += 1
        else:
            out.append((s, e, c))
        i = j + 1
    return out, censored


def test_vectorised_stays_equal_the_run_by_run_rule():
    rng = np.random.default_rng(4)
    for trial in range(300):
        F = int(rng.integers(1, 400))
        t = np.cumsum(rng.choice([0.5, 1.0], F))
        # sticky labels: corners 0..2 and -1 outside, in runs
        corner = np.repeat(rng.integers(-1, 3, F), rng.integers(1, 6, F))[:F]
        corner = np.where(rng.random(F) < 0.1, -1, corner)
        for rule, m in (
            ("any_exit", 0.0),
            ("min_exit", 0.0),
            ("min_exit", 1.0),
            ("min_exit", 2.5),
            ("min_exit", 100.0),
        ):
            got = events.corner_stays(t, corner, rule, m)
            want, cens = _stays_run_by_run(t, corner, rule, m)
            assert got.censored == cens
            assert list(zip(got.start.tolist(), got.end.tolist(), got.corner.tolist())) == [
                tuple(int(v) for v in w) for w in want
            ]
            assert np.array_equal(got.tau, t[got.end] - t[got.start])


def test_an_exit_of_exactly_the_minimum_ends_the_stay_whatever_the_rounding():
    """Sample times 0.1 s apart: an exit from frame 33 to 43 lasts 1 s, but t[43] - t[33] comes out
    0.9999999999999998 s (one from 10 to 20 exactly 1.0); a minimum exit of 1 s treats both alike:
    an exit of 1 s is not shorter than 1 s, so both end their stays, as under any exit."""
    t = np.arange(100) * 0.1
    assert t[43] - t[33] < 1.0 and t[20] - t[10] == 1.0
    corner = np.full(100, -1)
    corner[2:10] = 0  # a stay, an exit of 10 frames (10-19), back in corner 0 ...
    corner[20:33] = 0  # ... and again out for 10 frames (33-42), back in
    corner[43:60] = 0
    a, b = events.corner_stays(t, corner, "min_exit", 1.0), events.corner_stays(t, corner, "any_exit")
    assert len(b) == 3 and np.array_equal(a.tau, b.tau)
