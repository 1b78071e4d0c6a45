"""A run's spec (replicate.runspec): one constructor, keywords only, whose dict is the spec the plan
has always carried (same keys, same order, same types), so no run, seed or cache key changes."""
import copy
import dataclasses
import json

import pytest

from replicate import base, checker, figures, plan, readings, runspec
from replicate.readings import design
from replicate.runspec import RunSpec

CFG = checker.load(base.read_yaml(base.ROOT / "config.yaml"))
PLAN = plan.plan(CFG)


def legacy_spec(cfg, name, chamber_spec, Pe, v_r, fluct, n_shards, duration, record, model=None, lanes=1,
                start=None):
    """The spec dict as plan.plan's ``add`` built it before replicate.runspec (kept here as the reference)."""
    spec = {
        "name": name,
        "chamber": dict(chamber_spec, name=chamber_spec.get("name", name)),
        "Pe": float(Pe),
        "model": runspec.model_params(model or cfg["model"], Pe, v_r, fluct),
        "n_shards": int(n_shards),
        "lanes": int(lanes),
        "shard_duration_s": float(duration),
        "record_interval_s": float(record),
        "burn_in_s": float(cfg["analysis"]["burn_in_s"]),
        "seed": int(cfg["seed"]),
    }
    if start not in (None, "uniform"):
        spec["start"] = start
    spec["chamber"].pop("name")
    return spec


def same(a: dict, b: dict) -> bool:
    """Equal, with the same key order and the same types, all the way down (what json.dumps shows)."""
    return json.dumps(a) == json.dumps(b) and list(a) == list(b)


def test_every_planned_spec_is_a_runspec_unchanged():
    specs = list(PLAN.experiments.values())
    assert len(specs) > 100
    for spec in specs:
        again = RunSpec.from_dict(spec).as_dict()
        assert same(again, spec), spec["name"]
        assert [type(v) for v in again.values()] == [type(v) for v in spec.values()], spec["name"]
    assert any("start" in s for s in specs) and any("start" not in s for s in specs)  # both forms occur


def test_the_constructor_builds_the_dict_the_plan_built():
    """make(...).as_dict() equals the old positional add's dict for runs of every kind the plan makes:
    a named experiment, a v_r of its own, length fluctuations, a model overlay, a vertex start, a
    uniform start named, integers where floats are asked for."""
    sq, circ = CFG["chambers"]["square40"], CFG["chambers"]["circle20"]
    m = dict(CFG["model"], D_t_mm2_s=0.0, dt_s=0.01)
    cases = [
        (dict(name="a", chamber=sq, Pe=13.0, length_fluctuations=False, n_shards=4, duration_s=10000.0,
              record_interval_s=0.5, lanes=4), ("a", sq, 13.0, None, False, 4, 10000.0, 0.5), {"lanes": 4}),
        (dict(name="b", chamber=circ, Pe=1, v_r=6.9, length_fluctuations=False, n_shards=1, duration_s=2000,
              record_interval_s=1), ("b", circ, 1, 6.9, False, 1, 2000, 1), {}),
        (dict(name="c", chamber=sq, Pe=13.0, length_fluctuations=True, n_shards=2, duration_s=5000.0,
              record_interval_s=1.0, model=m, lanes=8), ("c", sq, 13.0, None, True, 2, 5000.0, 1.0),
         {"model": m, "lanes": 8}),
        (dict(name="d", chamber=sq, Pe=13.0, length_fluctuations=False, n_shards=1, duration_s=600.0,
              record_interval_s=0.1, start="vertex", model=m), ("d", sq, 13.0, None, False, 1, 600.0, 0.1),
         {"start": "vertex", "model": m}),
        (dict(name="e", chamber=sq, Pe=60.0, length_fluctuations=False, n_shards=1, duration_s=600.0,
              record_interval_s=0.1, start="uniform"), ("e", sq, 60.0, None, False, 1, 600.0, 0.1),
         {"start": "uniform"}),
    ]
    for kw, args, extra in cases:
        got = runspec.make(CFG, **kw).as_dict()
        assert same(got, legacy_spec(CFG, *args, **extra)), kw["name"]
    for name, e in CFG["experiments"].items():  # the named experiments, as the plan holds them
        got = runspec.make(CFG, name=name, chamber=CFG["chambers"][e["chamber"]], Pe=e["Pe"], v_r=e.get("v_r_mm_s"),
                           length_fluctuations=e["length_fluctuations"], n_shards=e["n_shards"],
                           duration_s=e["shard_duration_s"], record_interval_s=e["record_interval_s"],
                           lanes=e["lanes"]).as_dict()
        if name in PLAN.experiments:
            assert same(got, PLAN.experiments[name]), name


def test_as_dict_is_a_copy():
    """The dict is the caller's: editing it (the top-up sets its shards) leaves the RunSpec as it was."""
    spec = runspec.make(CFG, name="a", chamber=CFG["chambers"]["square40"], Pe=13.0, length_fluctuations=False,
                        n_shards=1, duration_s=1000.0, record_interval_s=1.0)
    d = spec.as_dict()
    d["chamber"]["size_mm"], d["model"]["v_r"] = 1.0, 0.0
    assert spec.as_dict()["chamber"]["size_mm"] == 40.0 and spec.as_dict()["model"]["v_r"] > 0
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.Pe = 1.0


def test_a_positional_call_is_refused():
    sq = CFG["chambers"]["square40"]
    with pytest.raises(TypeError):
        runspec.make(CFG, "a", sq, 13.0, False, 1, 1000.0, 1.0)
    with pytest.raises(TypeError):
        RunSpec("a", sq, 13.0, {}, 1, 1, 1000.0, 1.0, 200.0, 1)
    with pytest.raises(TypeError):
        design.run_spec(CFG, "a", sq, 13.0, CFG["model"], None, False, 1, 1000.0, 1.0)
    with pytest.raises(TypeError):  # a keyword of the old signature is not one of make's
        runspec.make(CFG, name="a", chamber=sq, Pe=13.0, fluct=False, n_shards=1, duration_s=1000.0,
                     record_interval_s=1.0)


def test_the_add_figures_receive_takes_keywords_only(monkeypatch):
    """The ``add`` a figure module's ``runs`` gets: the name, then keywords; positional settings (which
    of them is v_r, which the length fluctuations?) are refused."""
    got = []
    fig = figures.REGISTRY["fig3b"]

    def runs(cfg, add):
        got.append(add)
        return fig.runs(cfg, add)

    monkeypatch.setitem(figures.REGISTRY, "fig3b", dataclasses.replace(fig, runs=runs))
    planned = plan.plan(copy.deepcopy(CFG), sensitivity=False)
    add = got[0]
    sq = CFG["chambers"]["square40"]
    with pytest.raises(TypeError):
        add("x_pe13", sq, 13.0, None, False, 1, 1000.0, 1.0)
    main = next(n for n, s in planned.experiments.items() if s["Pe"] == 13.0 and s["chamber"] == sq
                and s["model"]["D_l"] == 0.0 and "start" not in s)
    o = planned.experiments[main]
    # the same physics with no more rod-time: the earlier run is reused, under its own name
    assert add("x_pe13", chamber=sq, Pe=13.0, length_fluctuations=False, n_shards=1, lanes=1,
               duration_s=o["shard_duration_s"], record_interval_s=o["record_interval_s"]) == main


def test_from_dict_refuses_an_unknown_or_missing_key():
    spec = dict(next(iter(PLAN.experiments.values())))
    with pytest.raises(ValueError, match="unknown key.*'v_r_mm_s'"):
        RunSpec.from_dict(dict(spec, v_r_mm_s=6.9))
    del spec["seed"]
    with pytest.raises(ValueError, match="missing key.*'seed'"):
        RunSpec.from_dict(spec)


def test_the_readings_specs_are_runspecs_unchanged():
    group = readings.screening_groups(CFG)[0]
    cell = group["cells"][0]
    specs = [s for runs in group["runs"] for s in runs.values()]
    specs += list(readings.refinement_runs(CFG, cell, 10)["specs"].values())
    for spec in specs:
        assert same(RunSpec.from_dict(spec).as_dict(), spec), spec["name"]
        assert spec["shard_duration_s"] / spec["record_interval_s"] == pytest.approx(
            round(spec["shard_duration_s"] / spec["record_interval_s"]))  # whole frames


def test_spec_json_is_the_runspecs_simulated_part_and_a_foreign_key_writes_nothing(tmp_path):
    """``spec.json`` beside a run's shards is written through the RunSpec (shards.write_spec ->
    RunSpec.simulated): the run's fields but the analysis's (runspec.NOT_SIMULATED), the same dict the
    shards' cache key stands for; a spec dict with a key no run has is refused when it is read (the job's
    RunSpec.from_dict), before anything is written."""
    from replicate import scenarios, shards, simio

    spec = next(iter(PLAN.experiments.values()))
    run = RunSpec.from_dict(spec)
    # the simulation job's params: the simulated dict, read back as a RunSpec without a burn-in
    job_run = RunSpec.from_dict(scenarios.sim_spec(spec))
    assert job_run.burn_in_s is None and job_run.as_dict() == scenarios.sim_spec(spec) == run.simulated()
    assert list(job_run.as_dict()) == list(scenarios.sim_spec(spec))  # the same keys in the same order
    shards.write_spec(job_run, tmp_path / "k" / "shard0.npz")
    written = json.loads((tmp_path / "k" / "spec.json").read_text())
    assert written == json.loads(json.dumps(run.simulated())) and "burn_in_s" not in written
    assert (tmp_path / "k" / "spec.json").read_text() == simio.spec_text(scenarios.sim_spec(spec))
    with pytest.raises(ValueError, match="unknown key.*'lanse'"):
        RunSpec.from_dict(dict(scenarios.sim_spec(spec), lanse=4))
    with pytest.raises(ValueError, match="missing key.*'lanes'"):
        RunSpec.from_dict({k: v for k, v in scenarios.sim_spec(spec).items() if k != "lanes"})
    with pytest.raises(TypeError, match="RunSpec"):
        shards.run_shard(scenarios.sim_spec(spec), 0, tmp_path / "bad" / "shard0.npz")
    assert not (tmp_path / "bad").exists()


def test_the_plan_is_a_frozen_record_read_by_name():
    """plan.plan returns a Plan (experiments, targets, roles, frames, the study as a StudyPlan, and what add()
    folded: substitutions), frozen."""
    assert isinstance(PLAN, plan.Plan) and isinstance(PLAN.sensitivity, plan.StudyPlan)
    assert [f.name for f in dataclasses.fields(PLAN)] == ["experiments", "targets", "roles", "frames", "sensitivity",
                                                         "substitutions"]
    assert isinstance(PLAN.substitutions, tuple) and all(isinstance(s, str) for s in PLAN.substitutions)
    with pytest.raises(dataclasses.FrozenInstanceError):
        PLAN.experiments = {}
    study = PLAN.sensitivity
    assert "default" in study.variants and set(study.experiments) == set(study.variants)
    assert plan.plan(copy.deepcopy(CFG), sensitivity=False).sensitivity == plan.StudyPlan()
    assert set(PLAN.targets) == set(PLAN.roles) == set(figures.REGISTRY)
