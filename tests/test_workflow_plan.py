"""The workflow's plan (replicate.workflow_plan; issue 50), built and checked without Snakemake, and the
rule files that read it: they hold no state of their own and change nothing while the workflow is parsed."""
import json
import re
from pathlib import Path

import pytest

from replicate import checker, scenarios, workflow_plan
from replicate import plan as experiment_plan
from replicate.base import merge, read_yaml

REPO = Path(__file__).resolve().parents[1]
RULES = REPO / "workflow" / "rules"
#: Snakemake's merged config where nothing overrides config.yaml
RAW = read_yaml(REPO / "config.yaml")


@pytest.fixture(scope="module")
def plan():
    return workflow_plan.build(RAW, REPO)


def test_the_plan_is_built_without_snakemake_and_frozen(plan):
    import dataclasses

    assert plan.active == scenarios.DEFAULT_ROOT and plan.roots[0] == scenarios.DEFAULT_ROOT
    assert set(plan.roots) == set(plan.cfgs) == set(plan.captions)
    with pytest.raises(dataclasses.FrozenInstanceError):
        plan.layout = None
    with pytest.raises(TypeError):
        plan.specs["x"] = {}
    # every run of every root has its keys, its shards and its analysis file
    for root in plan.roots:
        for e, spec in plan.plans[root].experiments.items():
            k = plan.simkey[root][e]
            assert plan.spec_of(k) == scenarios.sim_spec(spec) or plan.simkey[scenarios.DEFAULT_ROOT].get(e) != k
            assert len(plan.shards_of(e, root)) == spec["n_shards"]
            assert plan.analysis_of(e, root) == f"results/analysis/{plan.anakey[root][e]}.npz"
    assert plan.target_outputs("fig5")[:3] == ["results/figures/fig5.png", "results/figures/fig5.pdf",
                                               "results/metrics/fig5.json"]


def test_a_named_scenario_is_the_active_root(tmp_path):
    name = "converged"  # (a declared scenario of config.yaml)
    p = workflow_plan.build(dict(RAW, scenario=name), REPO)
    assert p.active == scenarios.root(name) and p.scenario_of[p.active] == name
    assert all(f.startswith(p.active + "/") for f in p.target_outputs("fig5"))
    assert p.target_outputs("fig5")[-1] == f"{p.active}/{scenarios.OVERRIDES_FILE}"
    assert p.notices and p.notices[-1][0] == "info"  # the scenario is announced


def test_a_bad_config_or_command_line_is_one_error_before_anything_is_planned():
    with pytest.raises(workflow_plan.ConfigError, match="model.dt_s"):
        workflow_plan.build(merge(RAW, {"model": {"dt_s": -1.0}}), REPO)
    with pytest.raises(workflow_plan.ConfigError, match="scenario"):
        workflow_plan.build(RAW, REPO, ["snakemake", "--config", "scenario=010"])


def test_measure_params_name_the_targets_runs_only(plan):
    mp = plan.measure_params("fig5", plan.active)
    assert mp["target"] == "fig5" and set(mp["experiments"]) == set(mp["analysed"]) | set(mp["framed"])
    assert mp is plan.measure_params("fig5", plan.active)  # one dict per (target, root)
    ins = plan.measure_inputs("fig5", plan.active)
    assert ins["analyses"] == [plan.analysis_of(e, plan.active) for e in mp["analysed"]]


def test_a_checkpoints_runs_come_from_its_output_and_change_no_state(plan, tmp_path, monkeypatch):
    """A run a checkpoint plans is found by its key in the checkpoint's output on disk (spec_of): the plan
    holds no registry that an input function fills."""
    monkeypatch.chdir(tmp_path)
    base = next(iter(plan.plans[plan.active].experiments.values()))
    spec = dict(base, name="topped", n_shards=2, seed=12345)
    key = scenarios.sim_key(spec)
    before = dict(plan.specs)
    with pytest.raises(KeyError):
        plan.spec_of(key)
    assert plan.shard_files({"topped": spec}) == {"topped": [f"results/sim/{key}/shard{i}.npz" for i in range(2)]}
    Path("results/readings").mkdir(parents=True)
    Path(workflow_plan.TOPUP).write_text(json.dumps([{"run": "topped", "spec": spec, "group": "g"}]))
    assert plan.spec_of(key) == scenarios.sim_spec(spec)
    assert plan.shards_of_key(key) == plan.shard_files({"topped": spec})["topped"]
    assert plan.topup_shards(workflow_plan.TOPUP, "g") == plan.shard_files({"topped": spec})
    assert plan.topup_shards(workflow_plan.TOPUP, "other") == {}
    assert key in plan.all_specs() and dict(plan.specs) == before  # found, not registered
    # a refinement with a second round: both rounds' shards, the cell's rods added up
    cell = {"lanes": 4, "runs": {"specs": {"m": spec}}}
    Path(workflow_plan.CALIBRATED).write_text(json.dumps([cell]))
    more_spec = dict(spec, seed=999)
    Path(workflow_plan.MORE).write_text(json.dumps([{"c": 0, "extra_lanes": 4, "adds_to": {"m": "m2"},
                                                     "runs": {"specs": {"m2": more_spec}}}]))
    r2 = plan.readings_round2(0, workflow_plan.CALIBRATED, workflow_plan.MORE)
    assert r2["cell"]["lanes"] == 8 and r2["cell"]["round"] == 2
    assert r2["shards"]["m"] == plan.shard_files({"m": spec})["m"] + plan.shard_files({"m2": more_spec})["m2"]
    refined = plan.readings_refined(workflow_plan.CALIBRATED, workflow_plan.MORE)
    assert refined == ["results/readings/refined2/cell0.json"]
    assert plan.spec_of(scenarios.sim_key(more_spec)) == scenarios.sim_spec(more_spec)


def test_common_smk_is_the_plan_and_jobs_smk_is_gone():
    assert not (RULES / "jobs.smk").exists()
    assert len((RULES / "common.smk").read_text().splitlines()) <= 40


#: a statement at a rule file's top level that binds or changes a name (not a rule, an include, a for
#: loop's header or a function)
_TOP_ASSIGN = re.compile(
    r"^(?!def |for |if |rule|checkpoint|include|ruleorder|onstart|configfile|report|#|\s)\S.*?(?<![=!<>])=(?!=)")
#: a call or statement that changes an object in place
_MUTATION = re.compile(
    r"\.(update|setdefault|append|extend|pop|clear|insert|remove)\(|^\s*\w+\[[^\]]*\]\s*=|\bglobal\b|\bnonlocal\b")


@pytest.mark.parametrize("smk", sorted(p.name for p in RULES.glob("*.smk")) + ["Snakefile"])
def test_no_rule_file_holds_or_changes_module_state(smk):
    """The rule files read the plan (P, built in common.smk) and hold no state: no top-level name but
    P (and package.smk's imports), no in-place change of any object."""
    path = REPO / smk if smk == "Snakefile" else RULES / smk
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines, 1):
        code = line.split("#")[0] if not line.lstrip().startswith(('"', "'")) else ""
        if smk != "package.smk":  # (package.smk puts this checkout's src/ first on sys.path)
            assert not _MUTATION.search(code), f"{smk}:{i} changes state: {line.strip()}"
        top = _TOP_ASSIGN.match(code)
        if top and not (smk == "common.smk" and code.startswith("P = ")) and smk != "package.smk":
            pytest.fail(f"{smk}:{i} binds a module-level name: {line.strip()}")


def test_a_run_served_by_another_of_other_statistics_is_announced(capsys):
    """Issue 52, item 3: ``add`` folds a run into an earlier one of the same physics whatever its rods and
    duration; the plan keeps one line per fold that changes them (not where only the frames differ), and the
    checker prints the figures' own."""
    cfg = checker.load(read_yaml(REPO / "config.yaml"))
    subs = experiment_plan.plan(cfg).substitutions
    fig7 = [s for s in subs if s.startswith("targets.fig7:")]
    assert fig7 == ["targets.fig7: run 'traj_pe13' (1 rod x 800 s, frames every 0.1 s) is run 'square_pe13' "
                    "(16 rods x 12600 s, frames every 0.1 s): the same physics, frames as fine and as much "
                    "rod-time; its numbers rest on that run's rods"]
    assert not [s for s in subs if s.startswith("targets.fig5:")]  # sweep_pe13 is square_pe13: the same rods
    assert checker.main([]) == 0
    out = capsys.readouterr().out
    served = [s for s in subs if not s.startswith("sensitivity")]
    assert f"{len(served)} run(s) a figure asked for are another run" in out and all(s in out for s in served)
