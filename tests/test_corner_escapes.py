"""Target corner_escapes (issue 28): its rules, its plan, its dt extrapolation, and that it stays out of
all_figures."""
import copy
from pathlib import Path

import numpy as np
import pytest
import yaml

from replicate import checker, config, figures, plan
from replicate.figures import corner_escapes
from replicate.fits import Estimate

ROOT = Path(__file__).resolve().parents[1]
BASE = yaml.safe_load((ROOT / "config.yaml").read_text())


def test_every_sliding_realisation_meets_every_wall_rule():
    t = BASE["targets"]["corner_escapes"]
    tags = [tag for tag, _ in corner_escapes.rules(t)]
    assert len(tags) == len(set(tags)) == len(t["sliding"]) * len(t["walls"]) == 9
    for _, over in corner_escapes.rules(t):
        assert over["corner_normal"] == "vertex" or over["wall_rule"] == "zero_normal"


def test_its_runs_start_at_the_vertex_without_translational_noise_at_every_dt():
    p = plan.plan(checker.load(copy.deepcopy(BASE)))
    t = BASE["targets"]["corner_escapes"]
    runs = p.roles["corner_escapes"]["escapes"]
    assert len(runs) == 9 * len(t["dt_s"])
    for name in runs:
        spec = p.experiments[name]
        assert spec["start"] == "vertex" and spec["model"]["D_t"] == 0.0 and spec["lanes"] >= 256
    assert sorted({p.experiments[n]["model"]["dt"] for n in runs}) == sorted(t["dt_s"])
    dflt = p.experiments[p.roles["corner_escapes"]["default_Dt"]]
    assert dflt["model"]["D_t"] > 0


def test_a_chamber_that_is_not_a_square_is_refused_by_name():
    cfg = copy.deepcopy(BASE)
    cfg["targets"]["corner_escapes"]["chamber"] = "circle20"
    with pytest.raises(config.ConfigError, match=r"targets.corner_escapes.chamber: got 'circle20', allowed: one of"):
        checker.load(cfg)


def test_the_extrapolation_recovers_a_straight_line_and_its_intercept_se():
    dts = [0.005, 0.0025, 0.00125]
    rates = [Estimate(2e-3 - 0.1 * d, 1e-4, 2e-3 - 0.1 * d - 1.96e-4, 2e-3 - 0.1 * d + 1.96e-4, 256, "1/s", "")
             for d in dts]
    r0, slope = corner_escapes.extrapolate(dts, rates)
    assert r0.value == pytest.approx(2e-3, rel=1e-9) and slope == pytest.approx(-0.1, rel=1e-9)
    x = np.array(dts)
    expected = 1e-4 * np.sqrt(np.sum(x**2) / (len(x) * np.sum(x**2) - np.sum(x) ** 2))  # OLS intercept se
    assert r0.se == pytest.approx(expected, rel=1e-6)


def test_it_is_built_by_name_only():
    assert not figures.REGISTRY["corner_escapes"].IN_ALL_FIGURES
    assert "corner_escapes" not in figures.ALL_FIGURES and "corner_angle" in figures.ALL_FIGURES
    import shutil
    import subprocess
    import sys

    exe = shutil.which("snakemake") or str(Path(sys.executable).with_name("snakemake"))
    out = subprocess.run([exe, "all_figures", "-n", "--forceall", "--quiet", "rules"], cwd=ROOT, capture_output=True,
                         text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "corner_angle" in out.stdout + out.stderr  # the dry run lists the jobs: the pattern can match
    assert "corner_escapes" not in out.stdout + out.stderr and "escape_" not in out.stdout + out.stderr
