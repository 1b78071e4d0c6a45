"""The job batching (replicate.batching): which runs share a job, which go first (issue 26)."""
from replicate import batching


def spec(n_shards=1, lanes=1, duration=1000.0, dt=0.005):
    return {"n_shards": n_shards, "lanes": lanes, "shard_duration_s": duration, "model": {"dt": dt}}


def test_rod_steps_is_the_kernels_work():
    assert batching.rod_steps(spec(n_shards=2, lanes=4, duration=100.0, dt=0.01)) == 2 * 4 * 100.0 / 0.01


def test_a_targets_small_runs_share_a_job_and_shared_or_big_runs_do_not():
    small, big = spec(duration=50.0), spec(duration=1e6)  # 1e4 and 2e8 rod-steps
    experiments = {"a": small, "b": small, "c": small, "d": big, "e": spec(n_shards=2, duration=50.0)}
    targets = {"f1": ["a", "b", "c", "d", "e"], "f2": ["c"]}
    b = batching.simulation_batches(targets, {}, {}, [], experiments)
    assert b == {"target_f1": ["a", "b"]}  # c is shared with f2, d is big, e has two shards
    # a figure's frames count as its own use; a lone small run is no batch
    assert batching.simulation_batches({"f": ["a"]}, {"f": ["b"]}, {}, [], experiments) == {"target_f": ["a", "b"]}
    assert batching.simulation_batches({"f": ["a"]}, {}, {}, [], experiments) == {}


def test_a_variants_own_runs_share_a_job():
    experiments = {k: spec(duration=1e6) for k in "xyzw"}
    sens = {"v1": ["x", "y"], "v2": ["z", "w"], "default": ["w"]}
    b = batching.simulation_batches({}, {}, sens, ["v1", "v2"], experiments)
    assert b == {"v1": ["x", "y"]}  # v2 shares w with the default variant: only z is its own, one run


def test_long_runs_go_first_unless_batched():
    specs = {"k1": spec(duration=1e6), "k2": spec(n_shards=4, duration=1e6), "k3": spec(duration=10.0)}
    assert batching.long_keys(specs, []) == ["k1", "k2"]
    assert batching.long_keys(specs, ["k1"]) == ["k2"]
    # per shard: 4 shards of a quarter of the limit each are not long
    assert batching.long_keys({"k": spec(n_shards=4, duration=batching.LONG_ROD_STEPS * 0.005 / 4)}, []) == []


def test_analysis_batches_follow_the_simulation_batches():
    sim = {"target_f": ["a", "b", "c"], "v": ["x", "y"]}
    anakey = {e: f"A{e}" for e in "abcxy"}
    assert batching.analysis_batches(sim, {"a", "b", "x"}, anakey) == {"target_f": ["Aa", "Ab"]}


def test_two_bins_balances_costliest_first():
    a, b = batching.two_bins([1, 5, 3, 3, 2], float)
    assert (a, b) == ([5, 2], [3, 3, 1])
    assert batching.two_bins([], float) == ([], [])
    a, b = batching.two_bins(["p", "q"], lambda _: 1.0)  # ties keep the given order, first bin first
    assert (a, b) == (["p"], ["q"])


def test_sensitivity_analyses_in_at_most_four_groups_with_a_runs_analyses_together():
    by_run = {("default", "r1"): ["a1", "a2"], ("default", "r2"): ["a3"], ("own", "r3"): ["a4"]}
    cost = {"a1": 1.0, "a2": 1.0, "a3": 5.0, "a4": 1.0}.__getitem__
    g = batching.sensitivity_analysis_groups(by_run, cost)
    assert g == {"sens_default_a": ["a3"], "sens_default_b": ["a1", "a2"], "sens_own_a": ["a4"]}
