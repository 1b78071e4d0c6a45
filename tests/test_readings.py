"""The readings search: its design is fixed by the config, its score is the scorecard's z, and the
target runs end to end on the tiny config."""
import copy
import json
import math
from pathlib import Path

import yaml

from replicate import config, readings

ROOT = Path(__file__).resolve().parents[1]
CFG = config.load(config.merge(yaml.safe_load((ROOT / "config.yaml").read_text()), yaml.safe_load((ROOT / "tests" / "tiny.yaml").read_text())))


def test_design_is_reproducible_from_the_config_alone():
    rc = CFG["readings"]
    a = readings.simulation_design(rc, readings.design_seed(CFG))
    assert a == readings.simulation_design(rc, readings.design_seed(CFG)) and len(a) == rc["design"]["n_simulation"]
    other = copy.deepcopy(CFG)
    other["readings"]["design"]["seed"] += 1
    full = config.load(yaml.safe_load((ROOT / "config.yaml").read_text()))
    d = readings.simulation_design(full["readings"], readings.design_seed(full))
    assert len({(p["dt_s"], p["sliding"], p["wall_rule"]) for p in d}) > len(d) // 2  # space-filling, not one corner
    assert {p["wall_rule"] for p in d} == {"excess", "zero_normal"}


def test_sampling_is_whole_frames_and_frames_follow_the_step():
    assert readings.record_interval(0.005, 0.1) == 0.1 and readings.record_interval(0.5, 0.1) == 0.5
    assert abs(readings.record_interval(0.03, 0.1) - 0.12) < 1e-12
    rc = copy.deepcopy(CFG["readings"])
    rc["analysis"]["sample_s"] = ["frames", 0.7]
    rc["design"]["n_analysis"] = 8
    for a in readings.analysis_design(rc, readings.design_seed(CFG, 0), 0.5):
        assert a["sample_interval_s"] in (0.5, 1.0)  # 0.7 s rounded up to whole 0.5 s frames
        assert 0.0 <= a["min_exit_s"] <= 10.0 or rc["analysis"]["min_exit_s"] == [0.0, 0.0]


def test_score_is_the_scorecards_z_summed_over_calibration_and_held_out_claims():
    calib, valid = readings.claims(CFG["readings"])
    m = {"fig5": {"metrics": {"mean_tau_Pe13": {"value": 37.0 + 8.0, "se": 0.0, "ci_low": 45.0, "ci_high": 45.0, "n": 1},
                              "Pe_at_tau37": {"value": 13.0, "se": 1.3, "ci_low": 10.0, "ci_high": 16.0, "n": 1}}}}
    sc = readings.score(m, calib, valid)
    assert math.isclose(sc["z"]["S_tau_pe13"], 1.0) and math.isclose(sc["z"]["S_pe_at_37s"], 0.0)
    assert math.isclose(sc["calibration"], 1.0) and sc["validation_n"] == 0 and "S_tau_a_dl0" in sc["missing"]
    assert readings.score({}, calib, valid)["calibration"] == math.inf  # a reading without the calibration numbers ranks last


def test_unknown_claim_ids_are_refused():
    base = yaml.safe_load((ROOT / "config.yaml").read_text())
    try:
        config.load(config.merge(base, {"readings": {"validation": ["S_nope"]}}))
    except config.ConfigError as e:
        assert "config key readings.validation: got 'S_nope', allowed: a claim id" in str(e)
    else:
        raise AssertionError("an unknown claim id must be refused")


def test_readings_target_on_the_tiny_config(tmp_path):
    import subprocess
    import sys

    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "--directory", str(tmp_path), "--cores", "2", "readings",
           "--configfile", str(ROOT / "config.yaml"), str(ROOT / "tests" / "tiny.yaml")]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    out = tmp_path / "results" / "readings"
    summary = (out / "summary.md").read_text()
    assert "## The best readings (refined)" in summary and "## Claims that no evaluated reading reproduces" in summary
    assert (tmp_path / "results" / "figures" / "readings.png").stat().st_size > 1000
    best = yaml.safe_load((out / "best_reading.yaml").read_text())
    assert set(best) == {"model", "analysis"} and "wall_rule" in best["model"]
    rows = json.loads((out / "refined" / "leader0.json").read_text())
    assert rows[0]["screened_as"] and rows[0]["lanes"] == 2 * CFG["readings"]["runs"]["lanes"]
    # a valid overlay: it passes the checks of a declared scenario's file (copied to protocols/ and
    # declared under scenarios:, it is a scorecard column at the sensitivity study's statistics)
    assert config.overlay_errors(config.load(yaml.safe_load((ROOT / "config.yaml").read_text())), best) == []


def test_an_ordering_claim_met_by_a_wide_margin_adds_nothing():
    below = {"compare": "below"}
    assert readings.discrepancy(below, -40.0) == 0.0 and readings.discrepancy(below, 2.0) == 4.0
    assert readings.discrepancy({"compare": "above"}, -3.0) == 9.0 and readings.discrepancy({"compare": "value"}, -3.0) == 9.0
