"""Invariants over long noisy runs in every chamber."""
import zlib

import numpy as np
import pytest
from tolerances import OUTSIDE_TOL

from replicate import dynamics, geometry

CHAMBERS = {
    "circle20": geometry.circle(20.0),
    "square40": geometry.square(40.0),
    "square20": geometry.square(20.0),
    "lshape40": geometry.l_shape(40.0),
}


@pytest.mark.parametrize("sliding", list(dynamics.SLIDING))
@pytest.mark.parametrize("D_l", [0.0, 3.6])
@pytest.mark.parametrize("Pe", [1.0, 13.0, 100.0])
@pytest.mark.parametrize("name", list(CHAMBERS))
def test_rod_stays_inside(name, Pe, D_l, sliding):
    ch = CHAMBERS[name]
    m = dynamics.RodModel.from_peclet(Pe, D_l=D_l, dt=0.01, sliding=sliding, dt_follows_length=D_l > 0)
    seed = zlib.crc32(repr((name, Pe, D_l, sliding)).encode())  # stable across processes
    tr = dynamics.simulate(ch, m, 1000.0, np.random.default_rng(seed), record_interval=0.01)
    for end in (tr.head, tr.tail):
        assert ch.signed_distance(end).max() <= OUTSIDE_TOL
    lo, hi = m.bounds
    assert tr.length.min() >= lo and tr.length.max() <= hi
    if D_l > 0:
        assert tr.length.max() - tr.length.min() > 1.0, "length fluctuations must be active"
    else:
        assert np.all(tr.length == m.l_r)
    c = tr.counters
    assert c["steps"] == 100_000
    # retries are bounded by construction (max_retries per step); in practice rare:
    assert c["tail_rejections"] <= (m.max_retries + 1) * c["steps"]
    assert c["tail_failures"] <= 1e-3 * c["steps"], c
    assert c["contact_steps"] > 0


@pytest.mark.parametrize("corner", list(dynamics.CORNER_NORMALS))
@pytest.mark.parametrize("sliding", list(dynamics.SLIDING))
@pytest.mark.parametrize("Pe", [1.0, 13.0, 100.0])
@pytest.mark.parametrize("name", list(CHAMBERS))
def test_rod_stays_inside_under_the_literal_wall_rule(name, Pe, sliding, corner):
    """wall_rule = zero_normal (the head's whole normal velocity removed) keeps the rod inside too,
    with either corner normal."""
    ch = CHAMBERS[name]
    m = dynamics.RodModel.from_peclet(Pe, dt=0.01, sliding=sliding, wall_rule="zero_normal", corner_normal=corner)
    seed = zlib.crc32(repr((name, Pe, sliding, "zero_normal") + ((corner,) if corner != "vertex" else ())).encode())
    tr = dynamics.simulate(ch, m, 500.0, np.random.default_rng(seed), record_interval=0.01)
    for end in (tr.head, tr.tail):
        assert ch.signed_distance(end).max() <= OUTSIDE_TOL
    assert tr.counters["contact_steps"] > 0 and tr.counters["tail_failures"] <= 1e-3 * tr.counters["steps"]


@pytest.mark.parametrize("Pe", [1.0, 13.0, 100.0])
def test_no_wall_crosses_the_body_in_the_l_shape(Pe):
    """The body rule (dynamics, "Body rule"): in the L-shape no wall ever crosses the rod's body
    (the notch, its reflex vertex, cannot cut it), every step recorded; without the rule it does."""
    ch = CHAMBERS["lshape40"]
    seed = zlib.crc32(repr(("body", Pe)).encode())
    depth = {}
    for rule in ("redraw", "none"):
        m = dynamics.RodModel.from_peclet(Pe, dt=0.01, body_rule=rule)
        run = dynamics.simulate_lanes(ch, m, 2000.0, np.random.default_rng(seed), 8, record_interval=0.01)
        f = run.frames
        e = np.stack([np.cos(f[..., 2]), np.sin(f[..., 2])], axis=-1)
        head = f[..., :2] + 0.5 * f[..., 3:4] * e
        tail = f[..., :2] - 0.5 * f[..., 3:4] * e
        for end in (head, tail):
            assert ch.signed_distance(end).max() <= OUTSIDE_TOL
        depth[rule] = ch.body_depth(tail, head)
        c = run.counter_totals()
        if rule == "redraw":
            assert c["body_rejections"] > 0 and c["tail_failures"] <= 1e-3 * c["steps"], c
        else:
            assert c["body_rejections"] == 0
    assert depth["redraw"].max() == 0.0, f"a wall crossed the body in {np.count_nonzero(depth['redraw'])} frames"
    assert depth["none"].max() > 0.1, "without the rule the notch cuts the body: the check must be able to fail"
