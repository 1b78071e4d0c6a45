"""The workflow-time summary of `python -m replicate.dev.bench --workflow RESULTS` (issue 8's breakdown by rule)."""
import pytest

from replicate.dev import bench


def _tsv(path, seconds):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"s\th:m:s\tmax_rss\n{seconds}\t0:00:01\t100.0\n")


def test_job_time_by_rule_and_the_share_outside_the_kernel(tmp_path, capsys):
    b = tmp_path / "benchmarks"
    _tsv(b / "simulate" / "sweep_pe13" / "shard0.tsv", 10.0)
    _tsv(b / "simulate" / "batch_target_fig5.tsv", 6.0)
    _tsv(b / "plot" / "fig5.tsv", 2.0)
    _tsv(b / "measure" / "fig5.tsv", 1.5)
    _tsv(b / "compile_kernels.tsv", 0.5)
    logs = tmp_path / "logs" / "simulate"
    logs.mkdir(parents=True)
    (logs / "sweep_pe13.log").write_text(
        "sweep_pe13 shard 0: 1 of 2 rod-s (50 %)\nsweep_pe13 shard 0: done in 8.00 s, 16 lanes, counters {}\n"
    )
    (logs / "batch.log").write_text("a shard 0: done in 2.50 s, 2 lanes\nb shard 0: done in 1.50 s, 2 lanes\n")
    w = bench.workflow_time(str(tmp_path))
    assert w["job_s"] == 20.0 and w["simulate_job_s"] == 16.0 and w["inside_run_shard_s"] == 12.0
    assert w["share_outside_kernel"] == pytest.approx(1 - 12.0 / 20.0)
    assert w["by_rule"]["simulation"] == {"jobs": 2, "job_s": 16.0}
    assert w["by_rule"]["plot_target"] == {"jobs": 1, "job_s": 2.0}
    assert list(w["by_rule"])[0] == "simulation"  # the costliest rule first
    bench.main(["--workflow", str(tmp_path)])
    out = capsys.readouterr().out
    assert "| simulation | 2 | 16.0 |" in out and "| all | 5 | 20.0 |" in out and "40.0 %" in out


def test_the_start_up_floor_takes_each_jobs_imports_off_its_job_time(tmp_path, capsys, monkeypatch):
    """``--startup``: a rule group's start-up is its script's top-level imports in a fresh interpreter
    (the script's own work left out), times its jobs; the floor share is the kernel's share of the rest."""
    b = tmp_path / "res" / "benchmarks"
    _tsv(b / "simulate" / "r" / "shard0.tsv", 10.0)
    _tsv(b / "plot" / "fig5.tsv", 3.0)
    _tsv(b / "plot" / "fig7.tsv", 3.0)
    logs = tmp_path / "res" / "logs" / "simulate"
    logs.mkdir(parents=True)
    (logs / "r.log").write_text("r shard 0: done in 6.00 s, 16 lanes\n")
    scripts = tmp_path / "scripts"
    scripts.mkdir()
    (scripts / "simulate.py").write_text("import json\nimport time\ntime.sleep(30)\n")  # the sleep is work
    (scripts / "plot.py").write_text("import os\nfrom pathlib import Path\nraise SystemExit(1)\n")
    assert "sleep" not in bench.script_imports(scripts / "simulate.py")
    monkeypatch.setattr(bench, "startup_seconds", lambda script, repeats: {"simulate.py": 1.0, "plot.py": 0.5}[
        script.name] if bench.script_imports(script) else 99.0)
    f = bench.startup_floor(str(tmp_path / "res"), scripts=scripts)
    assert f["startup_per_job_s"] == {"simulation": 1.0, "plot_target": 0.5}
    assert f["startup_s"] == 2.0 and f["job_s"] == 16.0
    assert f["share_outside_kernel"] == pytest.approx(1 - 6.0 / 16.0)
    assert f["floor_share"] == pytest.approx(1 - 6.0 / 14.0, abs=5e-4)  # rounded to 3 decimals
    monkeypatch.undo()
    real = bench.startup_seconds(scripts / "simulate.py", repeats=1)  # imports only: no 30 s sleep
    assert 0.0 < real < 20.0


def test_the_benchmark_runs_whole_at_a_tiny_size():
    """Issue 41: the benchmark crashed in its fast-route section after a kernel signature changed and
    nothing ran it; every section runs here, and its summary line is there and parses."""
    import re
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-m", "replicate.dev.bench", "--rod-steps", "2e4", "--repeats", "1",
                        "--interleaved", "5"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-2000:]
    m = re.search(r"^bench: kernel_ns_per_step=([\d.]+) rng_ns_per_step=([\d.]+) ratio=([\d.]+) steps_per_s=(\S+) "
                  r"repeats=5 kernel_spread=([\d.]+) draws_spread=([\d.]+)$", r.stdout, re.M)
    assert m, r.stdout[-2000:]
    assert float(m.group(1)) > 0 and float(m.group(2)) > 0 and float(m.group(4)) > 0
    # issue 53: the last line is the interleaved medians, their ratio the ratio of the medians
    il = re.search(r"^interleaved x 5: kernel ([\d., ]+) ns \(median ([\d.]+).*draws ([\d., ]+) ns \(median ([\d.]+)",
                   r.stdout, re.M)
    assert il, r.stdout[-2000:]
    kernel, draws = ([float(x) for x in il.group(k).split(", ")] for k in (1, 3))
    assert len(kernel) == len(draws) == 5
    assert abs(sorted(kernel)[2] - float(m.group(1))) < 0.06 and abs(sorted(draws)[2] - float(m.group(2))) < 0.06
    assert abs(float(m.group(3)) - float(m.group(1)) / float(m.group(2))) < 0.02
    assert "fast head-rule route in isolation" in r.stdout  # the section that crashed
    # every runner of the fast-route section reported (the separate test of that section, 25 s in CI, is this)
    assert all(name in r.stdout for name in bench._FAST_ROUTE_RUNNERS), r.stdout[-2000:]
