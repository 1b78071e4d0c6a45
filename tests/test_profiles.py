"""The execution profiles (profiles/local, profiles/slurm) and the resource sizing behind them.

The real cluster test is tests/slurm_ci.sh (called by .ci/run): a single-node Slurm, a target built
through profiles/slurm, its metrics equal to a local build's.  Here: what can be checked without a
scheduler."""
from __future__ import annotations

import subprocess
import sys

import pytest
import yaml
from conftest import ROOT

from replicate.dev import resources

SLURM = yaml.safe_load((ROOT / "profiles" / "slurm" / "config.yaml").read_text())
LOCAL = yaml.safe_load((ROOT / "profiles" / "local" / "config.yaml").read_text())


def rules() -> set[str]:
    r = subprocess.run(
        [sys.executable, "-m", "snakemake", "--list-rules"], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert r.returncode == 0, r.stderr[-2000:]
    # one rule per line, "name (docstring...)" where it has one; docstring lines are indented
    return {ln.split(" (")[0] for ln in r.stdout.splitlines() if ln.strip() and not ln[0].isspace()}


def test_the_slurm_profile_names_no_partition_or_account_and_only_real_rules():
    assert SLURM["executor"] == "slurm" and LOCAL["cores"] == 2
    text = (ROOT / "profiles" / "slurm" / "config.yaml").read_text()
    for key in ("slurm_partition", "slurm_account"):  # the user's, on the command line (docs/cluster.md)
        assert key not in SLURM.get("default-resources", {}), key
        assert all(key not in r for r in SLURM.get("set-resources", {}).values()), key
        assert key in text  # ... and the comment says how to give them
    known = rules()
    assert set(SLURM["set-resources"]) <= known, set(SLURM["set-resources"]) - known
    assert set(SLURM["groups"]) <= known
    assert set(SLURM["group-components"]) == set(SLURM["groups"].values())


def _write(root, rel, s, rss):
    f = root / rel
    f.parent.mkdir(parents=True, exist_ok=True)
    f.write_text(f"s\th:m:s\tmax_rss\tmax_vms\n{s}\t0:00:00\t{rss}\t1\n")


def test_resources_are_sized_from_the_longest_job_and_the_largest_peak(tmp_path):
    _write(tmp_path, "simulate/a/shard0.tsv", 12.0, 300.0)
    _write(tmp_path, "simulate/b/shard0.tsv", 200.0, 100.0)
    _write(tmp_path, "simulate/batch_dt0.1.tsv", 5.0, 50.0)
    _write(tmp_path, "measure/fig9.tsv", 5.0, 900.0)
    _write(tmp_path, "report/index.tsv", 0.5, "-")
    _write(tmp_path, "compile_kernels.tsv", 2.0, 150.0)
    got = resources.sized(tmp_path)
    assert got["simulate_rod"] == {
        "runtime": 14,
        "mem_mb": 1024,
        "cpus_per_task": 1,
    }  # ceil(4 x 200 / 60); 2 x 300 < 1024
    assert got["simulate_batch_*"]["runtime"] == resources.MIN_RUNTIME_MIN
    assert got["measure_target"]["mem_mb"] == 2048  # 2 x 900 MB, rounded up to a multiple of 256 MB
    assert got["report_index"]["mem_mb"] == resources.MIN_MEM_MB  # no peak recorded
    assert got["compile_kernels"]["runtime"] == 5
    assert resources.main([str(tmp_path / "nothing")]) == 1


def test_the_slurm_profile_asks_for_at_least_what_the_rules_measured():
    """A full local build's benchmarks (all_figures has run before pytest in CI) sized as
    `python -m replicate.dev.resources` does: the profile must ask for at least that, per rule, or its
    defaults must; a rule that grows past its resources fails here, not on the cluster."""
    bench = ROOT / "results" / "benchmarks"
    if not (bench / "compile_kernels.tsv").exists():
        pytest.skip("no full build's benchmarks here (CI builds all_figures before pytest)")
    default, overrides = SLURM["default-resources"], SLURM["set-resources"]
    families = {"simulate_batch_*": [], "sensitivity_*": ["sensitivity_reanalysis_a", "sensitivity_reanalysis_b",
                                                           "sensitivity_own_a", "sensitivity_own_b"]}
    short = []
    for rule, need in resources.sized(bench).items():
        names = families.get(rule) or [rule]
        if rule == "simulate_rod" or rule == "simulate_batch_*":
            continue  # their runtime comes from their rod-steps (workflow/rules/simulate.smk); memory below
        if rule == "readings_screen":  # one generated rule per group: sized in readings.smk's resources
            assert "runtime=60" in (ROOT / "workflow/rules/readings.smk").read_text() and need["runtime"] <= 60
            continue
        for name in names:
            asked = {**default, **overrides.get(name, {})}
            for key in ("runtime", "mem_mb"):
                if asked[key] < need[key]:
                    short.append(f"{name}: {key} {asked[key]} < {need[key]}")
    for rule in ("simulate_rod", "simulate_batch_*"):
        if rule in resources.sized(bench):
            mem = resources.sized(bench)[rule]["mem_mb"]
            if default["mem_mb"] < mem:
                short.append(f"{rule}: mem_mb {default['mem_mb']} < {mem}")
    assert not short, short


@pytest.mark.parametrize("profile", ["local", "slurm"])
def test_each_profile_plans_a_target(profile):
    extra = ["--slurm-no-account"] if profile == "slurm" else []
    r = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--profile", f"profiles/{profile}", "fig3cd", *extra],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, (r.stdout + r.stderr)[-2000:]
