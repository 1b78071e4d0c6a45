"""The job batching (replicate.batching): which runs share a job, which go first (issue 26)."""
import pytest

from replicate import batching, workflow_plan
from replicate.plan import Plan, StudyPlan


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


# ---------------------------------------------------------------------- the layout (batching.layout)
AN = {"d_c_mm": 1.0, "sample_interval_s": 0.5, "contact_rule": "c", "stay_end_rule": "s"}
AN.update(min_exit_s=0.0, burn_in_s=0.0)


def run(name, duration=50.0, n_shards=1):
    """A run's spec dict (replicate.runspec.RunSpec's fields; only the name, shards and duration matter here)."""
    return {
        "name": name, "chamber": {"shape": "square", "size_mm": 40.0}, "Pe": 13.0, "model": {"dt": 0.005},
        "n_shards": n_shards, "lanes": 1, "shard_duration_s": duration, "record_interval_s": 0.1,
        "burn_in_s": 0.0, "seed": 0,
    }


def caches(plans, analysis):
    """The shared caches, as the workflow's plan builds them (replicate.workflow_plan.caches)."""
    from replicate import workflow_plan

    return workflow_plan.caches(plans, {r: {"analysis": a} for r, a in analysis.items()})


def small_plan():
    """f1: three small runs of its own (a, b; fr drawn only) and c, shared with f2; f2: a long run L and
    the study's Pe-13 run; the study: the default variant, "si" re-analysing its runs at another
    sampling and "dt1" with three runs of its own; one screening group of two runs."""
    exps = {e: run(e) for e in ("a", "b", "fr", "c", "sq13", "sqdl", "circ", "sq60", "d13", "ddl", "dc")}
    exps["L"] = run("L", duration=1e6)
    default = {"main": "sq13", "dl": "sqdl", "circle": "circ", "sweep": ["sq13", "sq60"]}
    sens = {
        "variants": {
            "default": {"choice": "default", "analysis": AN},
            "si": {"choice": "sample_interval_s", "analysis": dict(AN, sample_interval_s=0.1)},
            "dt1": {"choice": "protocol", "analysis": AN},
        },
        "experiments": {"default": default, "si": dict(default), "dt1": {"main": "d13", "dl": "ddl", "circle": "dc"}},
    }
    targets = {"f1": ["a", "b", "c", None], "f2": ["c", "L", "sq13"]}
    study = StudyPlan(**sens)
    plans = {"results": Plan(experiments=exps, targets=targets, roles={}, frames={"f1": ["fr"]}, sensitivity=study)}
    specs, analyses, simkey, anakey = caches(plans, {"results": AN})
    groups = [{"name": "s0", "runs": [{"x1": run("x1"), "x2": run("x2")}]}]
    args = (simkey, anakey, specs, analyses, groups, [0.1, 1e-3])
    lay = batching.layout(plans, "results", "results", ["f1", "f2"], *args)
    return lay, specs, analyses, simkey["results"]


def made_once(rules: dict, keys) -> None:
    made = [k for ks in rules.values() for k in ks]
    assert len(made) == len(set(made)), "a key made by two rules"
    assert set(made) == set(keys)


def test_the_layout_gives_every_key_to_one_rule():
    lay, specs, analyses, key = small_plan()
    own, small = (key["d13"], key["dc"], key["ddl"]), (key["a"], key["b"], key["fr"])
    assert dict(lay.sim_batches) == {"dt1": own, "target_f1": small}
    assert key["L"] in lay.long and key["c"] in lay.single
    batched = {k for ks in lay.sim_batches.values() for k in ks}
    assert not batched & (set(lay.single) | set(lay.long)), "a batched key in a one-run rule's list"
    screened = set(lay.readings_sims["s0"])
    assert len(screened) == 2 and not screened & set(specs)
    made_once(lay.simulation_rules(), set(specs) | screened)
    assert set(lay.sens_new_analyses) == {lay.sens_akey[("si", e)] for e in lay.sens_runs["si"]}  # the rest: root's
    made_once(lay.analysis_rules(), set(analyses) | set(lay.sens_new_analyses))
    assert list(lay.analysis_batches) == ["target_f1"] and len(lay.analysis_batches["target_f1"]) == 2  # fr: none
    assert lay.sens_shared == ("default", "si") and lay.sens_own == ("dt1",) and lay.sens_protocols == ("dt1",)
    assert lay.sens_finest_dt == "dt0.001"
    assert {v for vs in lay.sens_batches.values() for v in vs} == set(lay.sens_variants)
    point = lay.sens_points["si"]
    assert point["analyses"]["sq13"] == f"results/analysis/{lay.sens_akey[('si', 'sq13')]}.npz"
    own_files = {f"results/analysis/{lay.sens_akey[('dt1', e)]}.npz" for e in ("d13", "ddl", "dc")}
    assert set(lay.sens_batch_analyses["own_a"]) == own_files
    assert lay.sim_batch_priority["target_f1"] == 5 and lay.sim_batch_runtime["target_f1"] == 5


def test_the_layout_is_frozen():
    import dataclasses

    import pytest

    lay = small_plan()[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        lay.single = ()
    with pytest.raises(TypeError):
        lay.sim_batches["x"] = ()
    assert isinstance(lay.single, tuple) and isinstance(lay.long, tuple)


def test_only_results_batches_the_studys_runs():
    """Under a named scenario (another active root) the study's own runs are simulated one per job,
    its analyses are still made (their groups) and the scenario's small runs are batched."""
    exps = {e: run(e) for e in ("sq13", "sqdl", "circ", "d13", "ddl", "dcirc")}
    default = {"main": "sq13", "dl": "sqdl", "circle": "circ"}
    sens = {
        "variants": {"default": {"choice": "default", "analysis": AN}, "dt1": {"choice": "protocol", "analysis": AN}},
        "experiments": {"default": default, "dt1": {"main": "d13", "dl": "ddl", "circle": "dcirc"}},
    }
    results = Plan(experiments=exps, targets={"f1": ["sq13"]}, roles={}, frames={}, sensitivity=StudyPlan(**sens))
    scen = Plan(experiments={"a": run("a"), "b": run("b")}, targets={"f1": ["a"]}, roles={}, frames={"f1": ["b"]})
    plans = {"results": results, "results/scenarios/s": scen}
    specs, analyses, simkey, anakey = caches(plans, {r: AN for r in plans})
    lay = batching.layout(plans, "results/scenarios/s", "results", ["f1"], simkey, anakey, specs, analyses, [])
    assert set(lay.sim_batches) == {"target_f1"}
    assert simkey["results"]["d13"] in lay.single
    grouped = {a for ks in lay.sens_analysis_groups.values() for a in ks}
    assert grouped == {anakey["results"][e] for e in exps if e != "sq13"}  # sq13 is f1's
    made_once(lay.simulation_rules(), set(specs))
    made_once(lay.analysis_rules(), set(analyses))


def test_the_layout_of_the_real_config():
    """config.yaml planned as the workflow plans it (replicate.workflow_plan.build): every planned key made by
    one rule."""
    from pathlib import Path

    from replicate import workflow_plan
    from replicate.base import read_yaml

    repo = Path(__file__).resolve().parents[1]
    plan = workflow_plan.build(read_yaml(repo / "config.yaml"), repo)
    lay = plan.layout
    screened = {k for ks in lay.readings_sims.values() for k in ks}
    roots = {k for r in plan.simkey for k in plan.simkey[r].values()}
    made_once(lay.simulation_rules(), roots | screened)
    made_once(lay.analysis_rules(), set(plan.analyses))
    assert lay.long and lay.sim_batches and lay.analysis_batches and lay.sens_analysis_groups
    assert {"simulate_batch_target_fig5", "simulate_batch_dt1"} <= set(lay.simulation_rules())
    assert set(lay.sens_batches) == {"reanalysis_a", "reanalysis_b", "own_a", "own_b"}
    assert {v for vs in lay.sens_batches.values() for v in vs} == set(lay.sens_variants)


def test_checkpoint_runs_reads_the_plans_that_exist(tmp_path):
    import json

    (tmp_path / "topup.json").write_text(json.dumps([{"run": "t1", "spec": {"n": 1}, "group": "s0"}]))
    (tmp_path / "cal.json").write_text(json.dumps([{"runs": {"specs": {"r1": {"n": 2}, "r2": {"n": 3}}}}]))
    paths = [(tmp_path / "topup.json", "topup"), (tmp_path / "cal.json", "plan"), (tmp_path / "more.json", "plan")]
    assert batching.checkpoint_runs(paths) == [{"t1": {"n": 1}}, {"r1": {"n": 2}, "r2": {"n": 3}}]
    assert batching.checkpoint_runs([(tmp_path / "none.json", "topup")]) == []


_PIN_SNAKEFILE = """from replicate import workflow_plan

ruleorder: long > one

rule all:
    input: expand("k/{k}.txt", k=["b1", "b2", "s", "L"])

rule batch:
    output: "k/b1.txt", "k/b2.txt"
    shell: "touch {output}"

rule one:
    output: "k/{key}.txt"
    wildcard_constraints: key=r"[^/]+"
    shell: "touch {output}"

rule long:
    output: "k/{key}.txt"
    wildcard_constraints: key="L"
    shell: "touch {output}"

for _clause in CLAUSES:
    workflow.ruleorder(*_clause)
"""


@pytest.mark.parametrize("clauses, made", [
    # the Snakefile's clauses (workflow_plan.rule_orders: the batch above the one-run rule it overlaps)
    ("workflow_plan.rule_orders(list(workflow.rules))",
     [("batch", "k/b1.txt, k/b2.txt"), ("long", "k/L.txt"), ("one", "k/s.txt")]),
    # a clause, not Snakemake's tie-break, decides: reversed, the rule with wildcards makes the batch's files
    ('[("one", "batch")]', [("long", "k/L.txt"), ("one", "k/b1.txt"), ("one", "k/b2.txt"), ("one", "k/s.txt")]),
])
def test_a_ruleorder_clause_gives_a_file_to_its_rule(tmp_path, clauses, made):
    """What the layout relies on (replicate.batching's docstring), pinned for the installed Snakemake: a
    ruleorder clause naming a batch and a rule with wildcards gives their common files to the one it ranks
    higher (the Snakefile declares every such pair: workflow_plan.rule_orders); a ruleorder gives a
    constrained wildcard rule its keys over an unconstrained one; no AmbiguousRuleException."""
    import re
    import subprocess
    import sys

    (tmp_path / "Snakefile").write_text(_PIN_SNAKEFILE.replace("CLAUSES", clauses))
    r = subprocess.run(
        [sys.executable, "-m", "snakemake", "-nc1", "-d", str(tmp_path), "-s", str(tmp_path / "Snakefile")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert sorted(re.findall(r"^rule (\w+):\n(?:    .*\n)*?    output: (.+)$", out, re.M)) == made, out[-3000:]


class _Rule:
    """What rule_orders reads of Snakemake's Rule, for a rule whose outputs match ``pattern`` (a regex)
    or, without one, are exactly ``files``."""

    def __init__(self, name, files=(), pattern=None):
        self.name, self.files, self.pattern = name, list(files), pattern

    def has_wildcards(self):
        return self.pattern is not None

    def is_producer(self, path):
        import re

        return bool(re.fullmatch(self.pattern, path)) if self.pattern else path in self.files

    def products(self):
        return self.files or [self.pattern]


def test_rule_orders_ranks_each_batch_above_the_wildcard_rules_that_overlap_it():
    rules = [
        _Rule("one", pattern=r"sim/[^/]+/shard\d+\.npz"),
        _Rule("long", pattern=r"sim/L\d/shard\d+\.npz"),
        _Rule("batch_a", ["sim/a/shard0.npz", "logs/batch_a.log"]),
        _Rule("batch_b", ["sim/b/shard0.npz", "sim/b/shard1.npz"]),
        _Rule("report", ["reports/index.html"]),
        _Rule("analyse_one", pattern=r"analysis/[^/]+\.npz"),
        _Rule("analyse_batch", ["analysis/a.npz"]),
    ]
    assert workflow_plan.rule_orders(rules) == [("batch_a", "batch_b", "one"), ("analyse_batch", "analyse_one")]
    assert workflow_plan.rule_orders(rules[:2] + rules[4:5]) == []  # nothing overlaps: nothing declared
