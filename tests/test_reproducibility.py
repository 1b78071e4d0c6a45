"""Seeds: same seed -> bit-identical frames; different seeds differ; shards reproduce."""
import numpy as np

from replicate import dynamics, geometry

SQ = geometry.square(40.0)
M = dynamics.RodModel.from_peclet(13.0, D_l=3.6)


def _frames(tr):
    return np.column_stack([tr.centre, tr.theta, tr.length, tr.contact_steps])


def test_same_seed_bit_identical():
    a = dynamics.simulate(SQ, M, 500.0, np.random.default_rng(42), record_interval=0.1)
    b = dynamics.simulate(SQ, M, 500.0, np.random.default_rng(42), record_interval=0.1)
    assert np.array_equal(_frames(a), _frames(b))
    assert a.counters == b.counters


def test_different_seeds_differ():
    a = dynamics.simulate(SQ, M, 50.0, np.random.default_rng(1), record_interval=0.1)
    b = dynamics.simulate(SQ, M, 50.0, np.random.default_rng(2), record_interval=0.1)
    assert not np.allclose(_frames(a), _frames(b))


def _sharded(root, n, T):
    children = np.random.SeedSequence(root).spawn(n)
    state, shards = None, []
    for ss in children:
        tr = dynamics.simulate(SQ, M, T, np.random.default_rng(ss), record_interval=0.1, initial=state)
        shards.append(tr)
        state = tr.final_state
    return shards


def test_consecutive_shards_reproducible_shard_by_shard():
    first = _sharded(2024, 3, 100.0)
    again = _sharded(2024, 3, 100.0)
    for a, b in zip(first, again):
        assert np.array_equal(_frames(a), _frames(b))
    # shard 2 alone, from shard 1's final state and its own spawned seed, is the same shard
    ss = np.random.SeedSequence(2024).spawn(3)[2]
    alone = dynamics.simulate(
        SQ, M, 100.0, np.random.default_rng(ss), record_interval=0.1, initial=first[1].final_state
    )
    assert np.array_equal(_frames(alone), _frames(first[2]))
    # consecutive shards join: each starts where the previous ended
    assert np.array_equal(_frames(first[1])[0, :4], first[0].final_state)


def test_lanes_same_seed_identical_and_independent_of_call_size(monkeypatch):
    """A lane run is its config alone: how it is cut into kernel calls does not change a bit."""
    a = dynamics.simulate_lanes(SQ, M, 200.0, np.random.default_rng(9), 8, record_interval=0.1)
    monkeypatch.setattr(dynamics.driver, "STEPS_PER_CALL", 1000)  # many small calls
    seen = []
    b = dynamics.simulate_lanes(
        SQ, M, 200.0, np.random.default_rng(9), 8, record_interval=0.1, progress=lambda d, t: seen.append(d)
    )
    assert np.array_equal(a.frames, b.frames)
    assert np.array_equal(a.counters, b.counters)
    assert np.array_equal(a.final_state, b.final_state)
    assert len(seen) > 10 and seen[-1] == 8 * round(200.0 / M.dt)
    # lanes are independent rods: they differ from each other
    assert not np.allclose(a.frames[:, 0], a.frames[:, 1])
