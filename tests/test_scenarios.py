"""Scenarios (issue 23): named readings in results/scenarios/NAME/, shared simulation and analysis caches,
and a notice for overrides in place.  Workflow cases run on tests/tiny.yaml."""
import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from replicate import analysis, base, checker, config, plan, scenarios
from replicate import base as base_errors

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile")]
TINY = [str(ROOT / "config.yaml"), str(ROOT / "tests" / "tiny.yaml")]
BASE = yaml.safe_load((ROOT / "config.yaml").read_text())


def smk(d, *args, configs=(), extra=()):
    cmd = SNAKEMAKE + ["--directory", str(d), "--configfile", *TINY, *configs, *args, *extra]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=900, cwd=ROOT)


def jobs(out: str) -> set[str]:
    return {ln.split()[1].rstrip(":") for ln in out.splitlines() if ln.startswith(("rule ", "localrule "))}


# ---------------------------------------------------------------------- keys and resolution
def _spec():
    cfg = checker.load(BASE)
    return plan.plan(cfg, sensitivity=False).experiments["square_pe13"], cfg


def test_the_analysis_keys_are_one_list_of_analysis_settings():
    """One definition (replicate.scenarios), which the analysis uses for what it records; each is a key
    of the config's analysis section."""
    spec, cfg = _spec()
    assert analysis.ANALYSIS_KEYS is scenarios.ANALYSIS_KEYS
    assert set(scenarios.ANALYSIS_KEYS) < set(cfg["analysis"]), set(scenarios.ANALYSIS_KEYS) - set(cfg["analysis"])


def test_a_run_is_keyed_by_what_its_shards_depend_on():
    spec, cfg = _spec()
    k = scenarios.sim_key(spec)
    assert k.startswith("square_pe13-") and base.SAFE_NAME.fullmatch(k)
    assert scenarios.sim_key(dict(spec, burn_in_s=500.0)) == k  # the burn-in is the analysis's
    for change in (
        {"Pe": 20.0},
        {"lanes": 8},
        {"seed": 1},
        {"shard_duration_s": 1e4},
        {"model": dict(spec["model"], dt=0.01)},
        {"name": "other"},
    ):
        assert scenarios.sim_key(dict(spec, **change)) != k, change
    a = scenarios.analysis_key(spec, cfg["analysis"])
    assert a.startswith(k + "-a")
    assert scenarios.analysis_key(spec, dict(cfg["analysis"], tau_fit="loglinear")) == a  # a fit choice: same analysis
    assert scenarios.analysis_key(spec, dict(cfg["analysis"], d_c_mm=2.5)) != a
    # a name that is no safe path component still gives a safe key (issue 27, item 1)
    assert base.SAFE_NAME.fullmatch(scenarios.sim_key(dict(spec, name="../../../../tmp/x\n")))


def test_resolve_in_place_and_named():
    load = lambda raw, active: checker.load(raw, scenarios=active)  # noqa: E731
    over = config.merge(BASE, {"analysis": {"d_c_mm": 2.5}})
    r = scenarios.resolve(over, BASE, load)
    assert r.active == "results" and r.overridden == ["analysis.d_c_mm"]
    assert "analysis.d_c_mm" in scenarios.notice(r.overridden) and scenarios.notice([]) is None
    assert set(r.configs) | {f"results/scenarios/{n}" for n in r.unbuildable} == \
        {"results"} | {f"results/scenarios/{n}" for n in BASE["scenarios"]}
    assert r.unbuildable == {}  # every scenario config.yaml declares builds every figure (issue 23)
    coarse = config.merge(BASE, {"scenarios": {"coarse": "tests/protocols/coarse_step.yaml"}})
    rc = scenarios.resolve(coarse, coarse, load)
    assert "coarse" in rc.unbuildable and "whole multiple of model.dt_s=4.0" in rc.unbuildable["coarse"]
    with pytest.raises(base.ConfigError, match="'coarse' cannot"):
        scenarios.resolve(dict(coarse, compare_scenarios=["coarse"]), coarse, load)
    r = scenarios.resolve(dict(over, scenario="dc25"), BASE, load)
    assert r.active == "results/scenarios/dc25" and r.overridden == []
    assert r.configs["results"]["analysis"]["d_c_mm"] == 3.0  # results/ keeps config.yaml's reading
    assert r.configs["results/scenarios/dc25"]["analysis"]["d_c_mm"] == 2.5
    r = scenarios.resolve(dict(BASE, scenario="converged"), BASE, load)  # a declared one: its overlay
    assert r.configs["results/scenarios/converged"]["model"]["dt_s"] == 0.00125
    assert (
        scenarios.resolve(dict(over, scenario=40), BASE, load).active == "results/scenarios/40"
    )  # --config scenario=40 (with overrides: a new name needs them)
    for name in ("a/b", "..", "x" * 65, ".x", True, ["a"]):
        with pytest.raises(base.ConfigError, match="config key scenario: got"):
            scenarios.resolve(dict(BASE, scenario=name), BASE, load)
    with pytest.raises(base.ConfigError, match="config key compare_scenarios.0: got 'nosuch'"):
        scenarios.resolve(dict(BASE, compare_scenarios=["nosuch"]), BASE, load)
    assert scenarios.resolve(dict(BASE, compare_scenarios="converged,bodylength_exit"), BASE, load).overridden == []


def test_one_rule_for_a_named_scenario():
    """Issue 39, items 1, 3, 4: config.yaml, then the protocol declared for the name (in config.yaml
    or an override file), then overrides of keys the protocol does not set; a contradicting override,
    an undeclared name without overrides and a near-miss of a declared name are refused."""
    load = lambda raw, active: checker.load(raw, scenarios=active)  # noqa: E731
    # 1: declared in an override file, built by name: its protocol applies (it did not)
    decl = config.merge(BASE, {"scenarios": {"x": "protocols/converged.yaml"}})
    r = scenarios.resolve(dict(decl, scenario="x"), BASE, load)
    assert r.configs["results/scenarios/x"]["model"]["dt_s"] == 0.00125
    assert r.announced == ["scenario x: config.yaml + protocol protocols/converged.yaml"]
    # 3: an override that contradicts the protocol is refused, one it does not set is applied and announced
    with pytest.raises(base.ConfigError, match=r"the overrides set model.dt_s = 0.01, which its protocol "
                                               r"protocols/converged.yaml sets to 0.00125"):
        scenarios.resolve(config.merge(BASE, {"scenario": "converged", "model": {"dt_s": 0.01}}), BASE, load)
    r = scenarios.resolve(config.merge(BASE, {"scenario": "converged", "analysis": {"d_c_mm": 2.5}}), BASE, load)
    assert r.configs["results/scenarios/converged"]["analysis"]["d_c_mm"] == 2.5
    assert "your overrides of analysis.d_c_mm" in r.announced[0]
    # 4: a typo: no overrides, or a near-miss of a declared name
    with pytest.raises(base.ConfigError, match="allowed: a declared scenario"):
        scenarios.resolve(dict(BASE, scenario="brand_new"), BASE, load)
    with pytest.raises(base.ConfigError, match="did you mean 'converged'"):
        scenarios.resolve(config.merge(BASE, {"scenario": "convergd", "analysis": {"d_c_mm": 2.5}}), BASE, load)
    # issue 52: a typo without overrides gets the suggestion too (it got the list of every name)
    with pytest.raises(base.ConfigError, match="did you mean 'converged'"):
        scenarios.resolve(dict(BASE, scenario="convergd"), BASE, load)
    # issue 51: a name config.yaml declares cannot be re-pointed, nor removed and then named
    with pytest.raises(base.ConfigError, match="config key scenarios.converged: got 'protocols/search_best.yaml'"):
        scenarios.resolve(config.merge(BASE, {"scenarios": {"converged": "protocols/search_best.yaml"}}), BASE, load)
    gone = dict(BASE, scenarios={k: v for k, v in BASE["scenarios"].items() if k != "converged"}, scenario="converged")
    with pytest.raises(base.ConfigError, match="allowed: a scenario your overrides do not remove"):
        scenarios.resolve(gone, BASE, load)


# ---------------------------------------------------------------------- the workflow
@pytest.fixture(scope="module")
def default_fig9(tmp_path_factory):
    d = tmp_path_factory.mktemp("scenarios")
    r = smk(d, "--cores", "2", "fig9")
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    return d


def test_an_analysis_scenario_simulates_nothing_and_leaves_results_alone(default_fig9, tmp_path):
    """The issue's "done when": fig9 of a d_c = 2.5 mm scenario reuses every shard; results/ is untouched."""
    d = default_fig9
    before = {p: p.read_bytes() for p in (d / "results" / "metrics").glob("*.json")}
    over = tmp_path / "dc25.yaml"
    over.write_text("analysis:\n  d_c_mm: 2.5\n")
    r = smk(d, "--cores", "2", "fig9", configs=[str(over)], extra=["--config", "scenario=dc25"])
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-4000:]
    ran = jobs(out)
    assert "measure_target" in ran and "analyse_experiment" in ran, ran
    assert not {j for j in ran if j.startswith(("simulate", "compile"))}, ran
    assert {p: p.read_bytes() for p in (d / "results" / "metrics").glob("*.json")} == before
    m = json.loads((d / "results" / "scenarios" / "dc25" / "metrics" / "fig9.json").read_text())
    assert m["analysis"]["d_c_mm"] == 2.5
    default = json.loads((d / "results" / "metrics" / "fig9.json").read_text())
    assert default["analysis"]["d_c_mm"] == 3.0 and m["seeds"] == default["seeds"]  # the same runs
    assert (d / "results" / "scenarios" / "dc25" / "figures" / "fig9.png").stat().st_size > 1000
    # every run's spec is readable beside its shards
    for spec in (d / "results" / "sim").glob("*/spec.json"):
        s = json.loads(spec.read_text())
        assert spec.parent.name == scenarios.sim_key(s)


def test_snakemakes_report_works_after_a_partial_build(default_fig9, tmp_path):
    """Issue 25, item 6: the README's command, with the target built, after a build of fig9 alone."""
    out = tmp_path / "report.html"
    r = smk(default_fig9, "--report", str(out), "fig9")
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    assert out.stat().st_size > 10_000 and "fig9" in out.read_text(errors="replace")


def test_an_override_in_place_is_announced(default_fig9, tmp_path):
    d = default_fig9
    over = tmp_path / "dc.yaml"
    over.write_text("analysis:\n  d_c_mm: 2.5\n")
    r = smk(d, "-n", "fig9", configs=[str(over)])
    assert r.returncode == 0
    (line,) = [ln for ln in (r.stdout + r.stderr).splitlines() if "results/ now holds a non-default reading" in ln]
    assert "these config keys differ from config.yaml:" in line and "analysis.d_c_mm" in line
    r = smk(d, "-n", "fig9")  # tiny.yaml itself differs from config.yaml: named too
    assert (
        "results/ now holds a non-default reading" in r.stdout + r.stderr
        and "analysis.burn_in_s" in r.stdout + r.stderr
    )


def test_a_one_key_what_if_on_the_command_line_is_applied_as_a_file_would_be(default_fig9, tmp_path):
    """Issue 52, item 1: ``--config 'analysis={d_c_mm: 2.5}'`` sets the one key, a number (Snakemake's parser
    hands it over as text), keeps the rest of the section, and is announced and planned as the same key in a
    --configfile is; a bad value typed so is refused by the key's own rule."""
    d = default_fig9
    over = tmp_path / "dc.yaml"
    over.write_text("analysis:\n  d_c_mm: 2.5\n")
    by_file = smk(d, "-n", "fig9", configs=[str(over)])
    by_cli = smk(d, "-n", "fig9", "--config", "analysis={d_c_mm: 2.5}")
    assert by_file.returncode == 0 and by_cli.returncode == 0, (by_cli.stdout + by_cli.stderr)[-3000:]
    notice = [[ln for ln in (r.stdout + r.stderr).splitlines() if "non-default reading" in ln]
              for r in (by_file, by_cli)]
    assert notice[0] == notice[1] and "analysis.d_c_mm" in notice[1][0]
    # the same jobs: fig9 measured anew at d_c = 2.5 mm (built at the default), none simulated
    assert jobs(by_cli.stdout) == jobs(by_file.stdout) and "measure_target" in jobs(by_cli.stdout)
    assert "simulate_rod" not in jobs(by_cli.stdout)
    bad = smk(d, "-n", "fig9", "--config", "analysis={d_c_mm: -1}")
    assert bad.returncode != 0
    assert "config key analysis.d_c_mm: got -1, allowed: a number > 0" in bad.stdout + bad.stderr


def test_a_scenario_beside_an_invalid_config_yaml_says_where_the_key_goes():
    """A newcomer's figure entry only in an override file: under scenario=NAME results/'s reading is config.yaml
    alone, validated too; the refusal says so and where the key goes (it named neither)."""
    base = json.loads(json.dumps(BASE))
    del base["analysis"]["d_c_mm"]
    with pytest.raises(base_errors.ConfigError) as err:
        checker.resolve_all(dict(json.loads(json.dumps(BASE)), scenario="converged"), base)
    msg = str(err.value)
    assert msg.startswith("config.yaml alone (results/'s reading, beside which scenario 'converged' is built) is "
                          "invalid:") and "d_c_mm" in msg and "goes in config.yaml itself" in msg


def test_nested_and_dotted_command_line_values_are_typed_as_in_a_file(capsys):
    """config.typed_config_values: the nested values of --config pairs get a --configfile's types; a dotted key is
    the nested key it names; the checker applies both, and says how snakemake takes a dotted one."""
    assert config.typed_config_values(["analysis={d_c_mm: 2.5}", "scenario=dc25", "model.dt_s=0.01",
                                     "targets.fig5.Pe=[10, 13.5]"]) == {
        "analysis": {"d_c_mm": 2.5}, "model": {"dt_s": 0.01}, "targets": {"fig5": {"Pe": [10, 13.5]}}}
    assert checker.main(["--config", "analysis.d_c_mm=2.5"]) == 0
    assert "snakemake takes it as --config 'analysis={d_c_mm: 2.5}'" in capsys.readouterr().out
    assert checker.main(["--config", "analysis.d_c_mm=-1"]) == 1
    assert "config key analysis.d_c_mm: got -1, allowed: a number > 0" in capsys.readouterr().err
    assert checker.main(["--config", "analysis={d_c_mm: -1}"]) == 1  # the rest of analysis kept: only this key
    err = capsys.readouterr().err.strip().splitlines()
    assert err[1:] == ["  config key analysis.d_c_mm: got -1, allowed: a number > 0"]


def test_a_scenario_built_alone_or_beside_the_default_gives_the_same_numbers(default_fig9, tmp_path):
    """bodylength_exit's fig9 built as the active scenario (on the cached runs of results/), and in a
    fresh folder beside results/'s fig9 in one run (by file targets): the same numbers."""
    d = default_fig9
    r = smk(d, "--cores", "2", "fig9", extra=["--config", "scenario=bodylength_exit"])
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    a = json.loads((d / "results" / "scenarios" / "bodylength_exit" / "metrics" / "fig9.json").read_text())
    beside = tmp_path / "beside"
    r = smk(beside, "--cores", "2", "results/metrics/fig9.json", "results/scenarios/bodylength_exit/metrics/fig9.json")
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    b = json.loads((beside / "results" / "scenarios" / "bodylength_exit" / "metrics" / "fig9.json").read_text())
    assert a["metrics"] == b["metrics"] and a["seeds"] == b["seeds"]
    assert a["analysis"]["min_exit_s"] == 8.6 and a["analysis"]["stay_end_rule"] == "min_exit"
    # results/'s scorecard asked for the scenario's column builds the scenario's metrics too
    r = smk(d, "-n", "scorecard", extra=["--config", "compare_scenarios=[bodylength_exit]"])
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    assert "results/scenarios/bodylength_exit/metrics/fig5.json" in r.stdout


def test_the_scorecard_names_its_reading_and_its_scenario_columns():
    from replicate import scorecard

    claims = scorecard.load_claims()
    rows = scorecard.scorecard(claims, {}, {scorecard.scenario_column("converged"): {}})
    md = scorecard.to_markdown(
        rows,
        protocols=[scorecard.scenario_column("converged")],
        reading={"scenario": None, "overridden": ["analysis.d_c_mm"]},
    )
    assert "- scenario converged (its own build, results/scenarios/converged/)" in md and "| scenario converged |" in md
    assert "Reading: **non-default** -- config.yaml with overrides of analysis.d_c_mm" in md
    md = scorecard.to_markdown(rows, reading={"scenario": "dc25", "overlay": ["analysis.d_c_mm = 2.5"]})
    assert "Simulation results (dc25): " in md
    assert "Reading: scenario `dc25` (results/scenarios/dc25/): analysis.d_c_mm = 2.5." in md
    assert "Reading: the default (config.yaml)." in scorecard.to_markdown(
        rows, reading={"scenario": None, "overridden": []}
    )


def test_a_scenario_that_cannot_build_every_figure_says_why(tmp_path):
    """A scenario with dt = 4 s cannot tile the figures' 0.1 s frames: building it names the reason,
    and declared, it does not block results/."""
    r = smk(
        tmp_path,
        "-n",
        "fig9",
        configs=[str(ROOT / "tests" / "protocols" / "coarse_step.yaml")],
        extra=["--config", "scenario=coarse"],
    )
    assert r.returncode != 0
    assert (
        "scenario 'coarse': invalid configuration" in r.stdout + r.stderr
        and "whole multiple of model.dt_s=4.0" in r.stdout + r.stderr
    )
    decl = tmp_path / "coarse.yaml"
    decl.write_text("scenarios: {coarse: tests/protocols/coarse_step.yaml}\n")
    assert smk(tmp_path, "-n", "fig9", configs=[str(decl)]).returncode == 0
