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


def _same_plan(a, b) -> bool:
    """Two plans hold the same roots, runs, analyses, layout and captions."""
    return (a.roots == b.roots and dict(a.specs) == dict(b.specs) and dict(a.analyses) == dict(b.analyses)
            and dict(a.simkey) == dict(b.simkey) and dict(a.anakey) == dict(b.anakey) and a.layout == b.layout
            and dict(a.captions) == dict(b.captions) and a.notices == b.notices and a.cfgs == b.cfgs)


def test_a_plan_read_back_is_the_plan_built(plan, tmp_path, monkeypatch):
    """Issue 53: every parse reads the plan built from the same inputs (replicate.plan_cache) instead of
    building it again; what it reads is what build gives, with the import graph the rules' inputs follow."""
    from replicate import plan_cache, provenance

    monkeypatch.chdir(tmp_path)  # the entries live in the working directory's .snakemake/
    first = plan_cache.load_or_build(RAW, REPO)
    (entry,) = (tmp_path / plan_cache.FOLDER).glob("*.pickle")
    again = plan_cache.load_or_build(RAW, REPO)
    assert again is not first and _same_plan(again, plan) and _same_plan(first, plan)
    with pytest.raises(TypeError):  # read back read-only, as built
        again.specs["x"] = {}
    script = REPO / "workflow" / "scripts" / "measure.py"
    parsed = provenance.sources(script)
    provenance._imports.cache_clear()
    provenance._closure.cache_clear()
    provenance.know_imports(plan_cache._import_graph(REPO))
    assert provenance.sources(script) == parsed
    # a damaged entry is built again and written whole
    entry.write_bytes(entry.read_bytes()[:1000])
    assert _same_plan(plan_cache.load_or_build(RAW, REPO), plan)
    assert _same_plan(plan_cache.load_or_build(RAW, REPO), plan) and entry.stat().st_size > 1000
    # a refused config is no entry
    with pytest.raises(checker.ConfigError):
        plan_cache.load_or_build(merge(RAW, {"model": {"dt_s": -1.0}}), REPO)
    assert len(list((tmp_path / plan_cache.FOLDER).glob("*.pickle"))) == 1


def test_the_plans_key_is_every_input_it_is_made_from(tmp_path, monkeypatch):
    """The entry's key changes with the config, the command line, config.yaml, a protocol, a schema, the
    paper's values, a declared scenario's file, a script and the checkpoints' outputs (which the plan reads
    where they exist); the package's own files enter it as they are (provenance.PACKAGE)."""
    import shutil

    from replicate import plan_cache

    base = tmp_path / "repo"
    for part in ("protocols", "workflow/schemas", "workflow/scripts"):
        shutil.copytree(REPO / part, base / part)
    for part in ("config.yaml", "workflow/paper_values.yaml"):
        shutil.copy(REPO / part, base / part)
    monkeypatch.chdir(tmp_path)
    keys = [plan_cache.key(RAW, base)]

    def changed(what):
        keys.append(plan_cache.key(*what) if isinstance(what, tuple) else plan_cache.key(RAW, base))
        assert keys[-1] != keys[-2], what

    assert plan_cache.key(RAW, base) == keys[0]  # the same inputs, the same key
    # keys of mixed types (a chamber named 40, which the checker refuses by name) are read, and told apart
    mixed, text = {"chambers": {40: {}, "a": {}}}, {"chambers": {"40": {}, "a": {}}}
    assert plan_cache.key(mixed, base) != plan_cache.key(text, base)
    changed((merge(RAW, {"analysis": {"d_c_mm": 2.5}}), base))
    changed((RAW, base, ["snakemake", "fig5"]))
    changed((RAW, base, [], [("scenario", "x")]))
    for rel in ("config.yaml", "protocols/converged.yaml", "workflow/schemas/config.schema.yaml",
                "workflow/paper_values.yaml", "workflow/scripts/measure.py"):
        f = base / rel
        f.write_text(f.read_text() + "\n# edited\n")
        changed(rel)
    own = base / "mine.yaml"
    own.write_text("model: {dt_s: 0.05}\n")
    keys.append(plan_cache.key(merge(RAW, {"scenarios": {"mine": "mine.yaml"}}), base))
    own.write_text("model: {dt_s: 0.02}\n")
    changed((merge(RAW, {"scenarios": {"mine": "mine.yaml"}}), base))
    ckpt = tmp_path / workflow_plan.CHECKPOINTS[0][0]
    ckpt.parent.mkdir(parents=True)
    ckpt.write_text("[]")
    changed("a checkpoint's output")
