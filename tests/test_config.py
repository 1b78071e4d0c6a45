"""Config validation: every kind of mistake is named before anything runs."""
import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from replicate import checker, config, plan, seeds
from replicate.base import read_yaml

ROOT = Path(__file__).resolve().parents[1]
BASE = yaml.safe_load((ROOT / "config.yaml").read_text())


def bad(edit):
    cfg = copy.deepcopy(BASE)
    edit(cfg)
    with pytest.raises(config.ConfigError) as e:
        checker.load(cfg)
    return str(e.value)


def test_default_config_is_valid_and_plans_every_target():
    cfg = checker.load(BASE)
    p = plan.plan(cfg)
    assert set(p.targets) == {
        "fig2d",
        "fig3b",
        "fig3cd",
        "fig4d",
        "fig4e",
        "fig5",
        "fig6b",
        "fig7",
        "fig8",
        "fig9",
        "polygon",
        "corner_angle",
        "corner_escapes",
        "movies",
    }
    # the Pe = 13 square run is shared, not duplicated
    assert "square_pe13" in p.targets["fig5"] and "sweep_pe13" not in p.experiments


def test_wrong_type():
    msg = bad(lambda c: c["model"].__setitem__("dt_s", "small"))
    assert "config key model.dt_s: got 'small', allowed: a value of type number" in msg


def test_out_of_range():
    msg = bad(lambda c: c["analysis"].__setitem__("d_c_mm", -3))
    assert "config key analysis.d_c_mm: got -3, allowed: a number > 0" in msg


def test_unknown_key():
    msg = bad(lambda c: c["model"].__setitem__("D_rr", 1.0))
    assert "config key model.D_rr: unknown key" in msg


def test_unknown_choice():
    msg = bad(lambda c: c["analysis"].__setitem__("stay_end_rule", "whenever"))
    assert "config key analysis.stay_end_rule: got 'whenever', allowed: one of 'any_exit', 'min_exit'" in msg


def test_unknown_chamber():
    msg = bad(lambda c: c["experiments"]["square_pe13"].__setitem__("chamber", "hexagon40"))
    assert "config key experiments.square_pe13.chamber: got 'hexagon40', allowed: one of the chambers" in msg


def test_unknown_chamber_shape():
    msg = bad(lambda c: c["chambers"].__setitem__("tri", {"shape": "triangle", "size_mm": 3}))
    assert "config key chambers.tri.shape: got 'triangle'" in msg


def test_a_figure_role_must_name_an_experiment():
    msg = bad(lambda c: c["experiments"].pop("square_pe13_dl"))
    assert "config key targets.fig9.roles.fluct: got 'square_pe13_dl', allowed: one of the experiments" in msg
    assert "config key targets.fig8.roles.fluct" in msg


def test_sample_interval_not_multiple_of_record_interval():
    msg = bad(lambda c: c["analysis"].__setitem__("sample_interval_s", 0.15))
    assert "config key analysis.sample_interval_s: got 0.15, allowed: a whole multiple" in msg


def test_record_interval_not_multiple_of_dt():
    msg = bad(lambda c: c["experiments"]["square_pe13"].__setitem__("record_interval_s", 0.0125))
    assert (
        "config key experiments.square_pe13.record_interval_s: got 0.0125, allowed: a whole multiple of model.dt_s"
        in msg
    )


def test_fig5_durations_must_match_pe_list():
    msg = bad(lambda c: c["targets"]["fig5"].__setitem__("shard_duration_s", [1000.0, 2000.0]))
    assert "config key targets.fig5.shard_duration_s: got 2 values" in msg


def test_length_bounds_around_l_r():
    msg = bad(lambda c: c["model"]["length"].__setitem__("l_min_mm", 16.0))
    assert "config key model.length" in msg and "l_min_mm <= l_r_mm <= l_max_mm" in msg


def test_polygon_not_simple_in_config():
    msg = bad(
        lambda c: c["chambers"].__setitem__(
            "bow", {"shape": "polygon", "vertices": [[0, 0], [10, 10], [10, 0], [0, 10]]}
        )
    )
    assert "config key chambers.bow" in msg and "not simple" in msg


def test_seeds_stable_and_distinct():
    spec = {"seed": 1, "name": "a"}
    a0 = seeds.shard_seed(spec, 0).generate_state(2)
    assert (a0 == seeds.shard_seed(spec, 0).generate_state(2)).all()
    assert not (a0 == seeds.shard_seed(spec, 1).generate_state(2)).all()
    assert not (a0 == seeds.shard_seed({"seed": 1, "name": "b"}, 0).generate_state(2)).all()


def test_lanes_must_be_a_positive_integer():
    msg = bad(lambda c: c["experiments"]["square_pe13"].__setitem__("lanes", 0))
    assert "config key experiments.square_pe13.lanes: got 0, allowed: a number >= 1" in msg
    msg = bad(lambda c: c["targets"]["fig5"].__setitem__("lanes", 2.5))
    assert "config key targets.fig5.lanes: got 2.5, allowed: a value of type integer" in msg


def test_circle_of_the_sensitivity_study_needs_two_rods():
    def one_rod(c):
        c["sensitivity"]["circle_n_shards"] = 1
        c["sensitivity"]["circle_lanes"] = 1

    assert "config key sensitivity.circle_lanes" in bad(one_rod) and "at least 2 rods" in bad(one_rod)


def test_layout_reaches_the_plan_and_keeps_the_rod_time():
    e = plan.plan(checker.load(BASE)).experiments["square_pe13"]
    assert (e["n_shards"], e["lanes"]) == (1, 16)
    # the analysed rod-time of the earlier 8 x 25000 s shards (burn-in 200 s each)
    assert e["n_shards"] * e["lanes"] * (e["shard_duration_s"] - e["burn_in_s"]) == 8 * (25000.0 - 200.0)


@pytest.mark.parametrize(
    "edit, words",
    [
        (
            lambda c: c["model"].__setitem__("dt_s", float("nan")),
            "config key model.dt_s: got nan, allowed: a finite number",
        ),
        (
            lambda c: c["model"].__setitem__("v_r_mm_s", float("inf")),
            "config key model.v_r_mm_s: got inf, allowed: a finite number",
        ),
        (
            lambda c: c["experiments"]["square_pe13"].__setitem__("Pe", float("nan")),
            "config key experiments.square_pe13.Pe: got nan",
        ),
        (
            lambda c: c["targets"]["fig5"].__setitem__("Pe", [1.0, float("inf")]),
            "config key targets.fig5.Pe.1: got inf",
        ),
    ],
)
def test_nan_and_infinity_are_refused(edit, words):
    """Issue 12, item 1: every bound check of the schema is false for NaN, so finiteness is checked first."""
    assert words in bad(edit)


def _bad_plan(over):
    with pytest.raises(config.ConfigError) as e:
        plan.plan(checker.load(config.merge(BASE, over)))
    return str(e.value)


def test_generated_runs_are_validated_before_any_job():
    """Issue 12, items 2 and 6: runs that targets and the sensitivity study generate are checked too."""
    assert (
        "run 'sweep_pe1' (from targets.fig5): record_interval_s = 0.0125 s, allowed: a whole multiple of its dt = "
        "0.005 s"
        in _bad_plan({"targets": {"fig5": {"record_interval_s": 0.0125}}})
    )
    assert "run 'sens_dt0.003_pe13' (from sensitivity): record_interval_s = 0.1 s" in _bad_plan(
        {"choices": {"dt_s": {"values": [0.003]}}}
    )
    assert (
        "run 'square_pe13' (from experiments.square_pe13): shard_duration_s = 1500.07 s, allowed: a whole multiple of "
        "its "
        "record_interval_s = 0.1 s" in _bad_plan({"experiments": {"square_pe13": {"shard_duration_s": 1500.07}}})
    )


def test_scenario_overlays_are_validated_like_the_config():
    """Issue 12, item 5 (protocols, now declared scenarios): a missing file, an unknown key and a bad
    value are refused; issue 23: so are a name that is no safe folder and a file outside the repository."""
    missing = bad(lambda c: c["scenarios"].__setitem__("gone", "protocols/gone.yaml"))
    assert "config key scenarios.gone: got 'protocols/gone.yaml'" in missing and "no such file" in missing
    msg = bad(lambda c: c["scenarios"].__setitem__("typo", "tests/bad_inputs/protocols/unknown_key.yaml"))
    assert "config key model.dt_ss: unknown key" in msg and "in scenario 'typo'" in msg
    msg = bad(lambda c: c["scenarios"].__setitem__("neg", "tests/bad_inputs/protocols/negative_dt.yaml"))
    assert "config key model.dt_s: got -1, allowed: a number > 0 (in scenario 'neg'" in msg
    assert "allowed: a relative path inside the repository" in bad(
        lambda c: c["scenarios"].__setitem__("abs", str(ROOT / "protocols" / "converged.yaml"))
    )
    assert "allowed: a relative path inside the repository" in bad(
        lambda c: c["scenarios"].__setitem__("up", "../x.yaml")
    )
    for name in ("a/b", "..", ".hidden", "x" * 65, "new\nline"):
        assert f"config key scenarios: got {name!r}, allowed: a name of 1-64 characters" in bad(
            lambda c: c["scenarios"].__setitem__(name, "protocols/converged.yaml")
        )


def test_rod_that_cannot_fit_is_refused_before_any_job():
    """Issue 12, item 3: found at parse time, not after 100 000 placement tries inside a job."""
    assert "run 'square_pe13' (from experiments.square_pe13): a rod of l_r = 15 mm cannot be placed" in \
        _bad_plan({"chambers": {"square40": {"shape": "square", "size_mm": 10.0}}})
    assert "run 'circle_r5' (from targets.fig4e): a rod of l_r = 15 mm cannot be placed" in _bad_plan(
        {"targets": {"fig4e": {"R_mm": [5]}}}
    )
    assert "config key targets.fig4d.R_mm: got 5.0, allowed: a radius > l_r/2 = 7.5 mm" in bad(
        lambda c: c["targets"]["fig4d"].__setitem__("R_mm", 5.0)
    )


def test_a_corner_radius_that_meets_the_next_corner_is_refused():
    """Issue 39, item 5: d_c 50 mm in the 40 mm square validated by type and was built (a calibrated-
    looking Pe of 8.6).  d_c must be below half the shortest wall of every chamber a run uses, for the
    analysis, the sensitivity study's variants and the readings search's grid alike."""
    msg = bad(lambda c: c["analysis"].__setitem__("d_c_mm", 50.0))
    assert "config key analysis.d_c_mm: got 50.0, allowed: below 10 mm, half the shortest wall (20 mm" in msg
    assert "chambers.lshape40" in msg
    msg = bad(lambda c: c["choices"]["d_c_mm"].__setitem__("search", [3.0, 12.0]))
    assert "config key choices.d_c_mm.search: got 12.0" in msg
    assert "choices.d_c_mm.values: got 11.0" in bad(lambda c: c["choices"]["d_c_mm"].__setitem__("values", [2.0, 11.0]))
    ok = copy.deepcopy(BASE)
    ok["analysis"]["d_c_mm"] = 9.5  # below half the L-shape's 20 mm wall: accepted
    assert checker.load(ok)["analysis"]["d_c_mm"] == 9.5


def test_plan_over_the_memory_budget_is_refused_with_its_size():
    """Issue 12, item 4: one shard's frames are bounded (config.MAX_SHARD_BYTES), the size is in the message."""
    msg = _bad_plan({"experiments": {"square_pe13": {"shard_duration_s": 2.0e6, "record_interval_s": 0.005}}})
    assert (
        "run 'square_pe13' (from experiments.square_pe13): one shard's frames would take 238.4 GiB" in msg
        and "at most 4 GiB" in msg
    )


def test_yaml_syntax_error_names_file_line_and_column(tmp_path, capsys):
    """Issue 12, item 11: Snakemake's loader says only "not valid JSON or YAML" for a --configfile;
    `python -m replicate.checker FILE` (the check the README points to) and every file the workflow
    reads itself (config.yaml, protocols) name the file, the line and the column."""
    f = tmp_path / "over.yaml"
    f.write_text("model:\n  dt_s: 0.01\n  sliding: [project\nanalysis:\n  d_c_mm: 2.0\n")
    assert checker.main([str(f)]) == 1
    err = capsys.readouterr().err
    # libyaml says "did not find expected ',' or ']'", the pure-Python parser "expected ',' or ']', but
    # got ':'": the place and what was expected are the same
    assert f"{f}, line 4, column 9: not valid YAML: " in err and "expected ',' or ']'" in err
    assert checker.main([str(ROOT / "tests" / "tiny.yaml")]) == 0
    assert "valid:" in capsys.readouterr().out
    f.write_text("- 1\n")
    assert (
        checker.main([str(f)]) == 1
        and "allowed: a mapping of config keys at the top level, got list" in capsys.readouterr().err
    )


def test_the_check_command_runs_as_a_module():
    import subprocess
    import sys

    r = subprocess.run(
        [sys.executable, "-m", "replicate.checker", str(ROOT / "tests" / "tiny.yaml")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0 and r.stdout.startswith("valid:"), r.stderr[-2000:]


def test_every_open_choice_is_declared_once_and_the_studies_derive_from_it():
    """Issue 23, item 1: the sensitivity study's variants and the readings search's space come from
    choices: alone; a new choice there is a new sensitivity variant and (with a search) a new dimension."""
    from replicate import choices, plan

    cfg = checker.load(BASE)
    variants = plan.sensitivity_variants(cfg)
    for name, c in cfg["choices"].items():
        for vname, label, value in choices.alternatives(c):
            v = variants[vname]
            assert v["choice"] == c["what"] and v["label"] == label
            section, *path = c["key"].split(".")
            node = v[section]
            for p in path:
                node = node[p]
            assert node == (config.merge(cfg[section][path[0]], value) if isinstance(value, dict) else value), vname
    assert cfg["readings"]["simulation"]["dt_s"] == cfg["choices"]["dt_s"]["search"]
    assert cfg["readings"]["analysis"]["d_c_mm"] == cfg["choices"]["d_c_mm"]["search"]
    assert cfg["readings"]["simulation"]["length_bounds_mm"] == [[7.5, 22.5], [10.0, 20.0]]
    # one new entry: a new variant, nothing else to edit
    more = copy.deepcopy(BASE)
    more["choices"]["burn_in_s"] = {
        "key": "analysis.burn_in_s",
        "what": "burn-in (s)",
        "paper": "silent",
        "needs": "analysis",
        "variant": "burnin",
        "values": [400.0],
    }
    v = plan.sensitivity_variants(checker.load(more))["burnin400"]
    assert v["analysis"]["burn_in_s"] == 400.0 and v["choice"] == "burn-in (s)"
    assert "config key choices.sliding.search: missing" in bad(lambda c: c["choices"]["sliding"].pop("search"))


def test_each_feature_checks_its_own_section():
    """Issue 23: a figure's, the sensitivity study's and the readings search's checks live in their own
    modules (``config_errors``); config.py names none of their keys, and each hook does refuse."""
    from replicate import choices, figures, sensitivity

    src = (Path(config.__file__)).read_text()
    for name in figures.REGISTRY:
        assert f"targets.{name}" not in src and f'["{name}"]' not in src, name
    for key in ("sensitivity.circle_lanes", "readings.runs", "readings.refine", "readings.calibration"):
        assert key not in src, key
    cfg = checker.load(read_yaml(ROOT / "config.yaml"))
    assert figures.config_errors(cfg) == sensitivity.config_errors(cfg) == choices.readings_errors(cfg) == []
    cfg["targets"]["fig4d"]["R_mm"] = 5.0
    cfg["targets"]["fig5"]["shard_duration_s"] = [1000.0]
    cfg["sensitivity"]["circle_lanes"] = 1
    cfg["readings"]["runs"]["Pe_main"] = 7.0
    got = figures.config_errors(cfg) + sensitivity.config_errors(cfg) + choices.readings_errors(cfg)
    for key in (
        "targets.fig4d.R_mm",
        "targets.fig5.shard_duration_s",
        "sensitivity.circle_lanes",
        "readings.runs.Pe_main",
    ):
        assert sum(f"config key {key}:" in m for m in got) == 1, (key, got)


def test_a_role_naming_a_folded_run_gets_the_run_it_was_folded_into():
    """Issue 27, item 3: a user run with the physics of an earlier one runs once; a figure role naming
    it resolves to that run (a KeyError at parse time before), and a name asked for twice with other
    settings is refused (tests/bad_inputs/69, 70)."""
    raw = read_yaml(ROOT / "config.yaml")
    raw["experiments"]["copy13"] = dict(raw["experiments"]["square_pe13"], lanes=2, shard_duration_s=1000.0)
    raw["targets"]["fig9"]["roles"]["rigid"] = "copy13"
    p = plan.plan(checker.load(raw), sensitivity=False)
    assert "copy13" not in p.experiments and p.roles["fig9"]["rigid"] == "square_pe13"
    assert p.targets["fig9"][0] == "square_pe13"


def test_an_override_removes_an_entry_with_null():
    """Issue 27, item 8: a deep merge cannot drop anything, so ``null`` removes an entry of
    experiments, chambers, scenarios or choices (base.REMOVABLE); what named it is then refused."""
    from replicate.base import merge

    tiny = merge(BASE, read_yaml(ROOT / "tests" / "tiny.yaml"))
    gone = {"scenarios": {"search_best": None, "bodylength_exit": None}}
    with pytest.raises(config.ConfigError, match=r"sensitivity.scenarios.1: got 'bodylength_exit'"):
        checker.resolve_all(merge(tiny, gone), BASE)  # the study still names them: refused by name
    r = checker.resolve_all(merge(tiny, dict(gone, sensitivity={"scenarios": ["converged"]})), BASE)
    assert [n for n in r.names.values() if n and not n.startswith("family_")] == ["converged"]
    with pytest.raises(
        config.ConfigError, match=r"targets.fig8.roles.fluct: got 'square_pe13_dl', allowed: one of the experiments"
    ):
        checker.resolve_all(merge(tiny, {"experiments": {"square_pe13_dl": None}}), BASE)
    with pytest.raises(config.ConfigError, match=r"config key analysis.burn_in_s: got None"):
        checker.resolve_all(merge(tiny, {"analysis": {"burn_in_s": None}}), BASE)  # not a removable section: refused


def test_the_checker_answers_help():
    """Issue 39, item 12: --help printed "No such file or directory: '--help'"."""
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-m", "replicate.checker", "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "python -m replicate.checker [OVERRIDE.yaml" in r.stdout and not r.stderr


@pytest.mark.parametrize("value, where", [("0x10", "results/scenarios/0x10"), ("null", "results/scenarios/null"),
                                          ("true", "results/scenarios/true"), ("010", None), ("1e3", None)])
def test_the_checker_reads_config_values_as_snakemake_does(value, where, tmp_path):
    """Issue 39, item 9: the checker read --config values with YAML (010 -> 8, null -> results/),
    Snakemake with its own parser; now both read them alike, and a name that does not read back as
    typed (010 is 10, 1e3 is 1000.0) is refused."""
    import subprocess
    import sys

    over = tmp_path / "o.yaml"
    over.write_text("analysis: {d_c_mm: 2.5}\n")
    r = subprocess.run([sys.executable, "-m", "replicate.checker", str(over), "--config", f"scenario={value}"],
                       capture_output=True, text=True, cwd=ROOT)
    if where:
        assert r.returncode == 0 and f"-> {where}:" in r.stdout, r.stdout + r.stderr
    else:
        assert r.returncode == 1 and f"got {value!r}, allowed: a name Snakemake reads back as typed" in r.stderr


def test_the_workflow_refuses_a_scenario_name_that_does_not_read_back():
    import shutil
    import subprocess
    import sys

    exe = shutil.which("snakemake") or str(Path(sys.executable).with_name("snakemake"))
    r = subprocess.run([exe, "-n", "fig3b", "--config", "scenario=010"], capture_output=True, text=True, cwd=ROOT,
                       timeout=300)
    assert r.returncode != 0 and "got '010', allowed: a name Snakemake reads back as typed" in r.stdout + r.stderr


def test_an_unbuildable_scenario_does_not_block_results_through_the_sensitivity_study():
    """Issue 39, item 12: a declared scenario that cannot be built is left out of the run, and of the
    sensitivity study too (its runs there blocked every target before)."""
    from replicate.base import merge

    over = {"scenarios": {"coarse": "tests/protocols/coarse_step.yaml"}, "sensitivity": {"scenarios": None}}
    r = checker.resolve_all(merge(BASE, over), BASE)
    assert "coarse" in r.unbuildable and list(r.plans)[0] == "results"
    variants = r.plans["results"].sensitivity.variants
    assert "protocol_coarse" not in variants and "protocol_converged" in variants


def _stated_with_a_default(raw: dict, sch: dict, path: tuple = ()) -> list[str]:
    """The keys ``raw`` states whose schema (through fixed ``properties`` only: an entry of a map, a new
    experiment say, has no home in config.yaml) also states a default (an object's ``{}`` aside)."""
    out = []
    if path and "default" in sch and sch["default"] != {}:
        out.append(".".join(path))
    if isinstance(raw, dict):
        for k, v in raw.items():
            if k in sch.get("properties", {}):
                out += _stated_with_a_default(v, sch["properties"][k], path + (k,))
    return out


def test_a_default_has_one_home():
    """Issue 50: a key config.yaml states has no default in workflow/schemas/config.schema.yaml nor in a figure's
    CONFIG_SCHEMA (they disagreed: fig5's module said n_shards 4, lanes 1 and 50000 s, config.yaml 1, 16 and a
    list; the schema's sensitivity.Pe ended at 200, config.yaml's at 120), and leaving it out of a merged
    configuration is an error that names it.  RodModel's defaults (for tests and dev/ measurements; every run of
    the workflow states its whole model from config.yaml, replicate.runspec.model_params) equal config.yaml's."""
    import dataclasses

    from replicate import dynamics

    raw = yaml.safe_load((ROOT / "config.yaml").read_text())
    found = _stated_with_a_default(raw, checker.schema())
    assert not found, found
    assert _stated_with_a_default({"a": {"b": 1}}, {"properties": {"a": {"properties": {"b": {"default": 2}}}}}) == \
        ["a.b"]  # the check can fail
    gone = copy.deepcopy(raw)
    del gone["targets"]["fig5"]["lanes"], gone["analysis"]["d_c_mm"]
    with pytest.raises(checker.ConfigError) as err:
        checker.load(gone)
    assert "lanes" in str(err.value) and "d_c_mm" in str(err.value)
    m = raw["model"]
    mine = {"v_r": m["v_r_mm_s"], "l_r": m["l_r_mm"], "D_t": m["D_t_mm2_s"], "dt": m["dt_s"], "sliding": m["sliding"],
            "wall_rule": m["wall_rule"], "corner_normal": m["corner_normal"], "body_rule": m["body_rule"],
            "head_rule_realisation": m["head_rule_realisation"], "dt_follows_length": m["dt_follows_length"],
            "max_retries": m["max_retries"]}
    defaults = {f.name: f.default for f in dataclasses.fields(dynamics.RodModel)}
    assert {k: defaults[k] for k in mine} == mine


def test_a_new_pe_list_takes_its_durations_by_the_defaults_rule():
    """Issue 52: `targets.fig5.Pe` alone is a what-if: each Pe's duration follows durations_by_pe's rule
    (its own value at a Pe it lists, log-log interpolation between, the first below, in proportion to Pe
    above), the default sweep keeps its table's durations exactly, and a duration list of the wrong length
    is still refused, naming the way out."""
    from replicate.figures import fig5

    raw = yaml.safe_load((ROOT / "config.yaml").read_text())
    f5 = checker.load(copy.deepcopy(raw))["targets"]["fig5"]
    assert f5["shard_duration_s"] == fig5.BY_PE
    table = f5["durations_by_pe"]
    assert fig5.durations(f5, f5["Pe"]) == table["shard_duration_s"] and f5["Pe"] == table["Pe"]
    new = copy.deepcopy(raw)
    new["targets"]["fig5"]["Pe"] = [0.5, 10.0, 13.0, 16.0, 300.0]
    got = fig5.durations(checker.load(new)["targets"]["fig5"], [0.5, 10.0, 13.0, 16.0, 300.0])
    assert got[0] == 5150.0 and got[2] == 12600.0 and got[4] == math.ceil(135150.0 * 300 / 200)
    assert 7650.0 < got[1] < 12600.0 and 12600.0 < got[3] < 15150.0
    assert abs(np.log(got[1]) - np.interp(np.log(10.0), np.log([8.0, 13.0]), np.log([7650.0, 12600.0]))) < 1e-3
    wrong = copy.deepcopy(new)
    wrong["targets"]["fig5"]["shard_duration_s"] = [5000.0, 6000.0]
    with pytest.raises(checker.ConfigError, match=r"got 2 values, allowed: one number, one per targets.fig5.Pe "
                                                  r"\(5\), or 'by_pe'"):
        checker.load(wrong)
    f5c = dict(f5, record_interval_s=0.86207)  # a coarse step's frames: a rule's duration is whole frames
    assert fig5.durations(f5c, [13.0]) == [12600.0]  # the table's own value as it is (a protocol adjusts it)
    for d in fig5.durations(f5c, [10.0, 16.0, 300.0]):
        assert abs(d / 0.86207 - round(d / 0.86207)) < 1e-6
    mine = copy.deepcopy(new)
    mine["targets"]["fig5"]["shard_duration_s"] = 3000.0  # given by the user: used as given
    assert fig5.durations(checker.load(mine)["targets"]["fig5"], [10.0, 300.0]) == [3000.0, 3000.0]
