"""The short progress view of a Snakemake run (snakemake_logger_plugin_replicate, profiles/default; issue 52):
what it prints, what it never hides, and that the workflow's runs use it."""
import logging
import os
import re
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from snakemake_interface_logger_plugins.common import LogEvent

import snakemake_logger_plugin_replicate as view

ROOT = Path(__file__).resolve().parents[1]


def handler(monkeypatch, quiet=(), dryrun=False, full=False):
    from snakemake.logging import DefaultFormatter

    if full:
        monkeypatch.setenv(view.FULL_VIEW_ENV, "full")
    else:
        monkeypatch.delenv(view.FULL_VIEW_ENV, raising=False)
    settings = SimpleNamespace(printshellcmds=False, nocolor=True, quiet=set(quiet), debug_dag=False,
                               verbose=False, show_failed_logs=False, stdout=False, dryrun=dryrun)
    h = view.LogHandler(settings, None)
    h.setFormatter(DefaultFormatter(settings.quiet, False))
    return h


def rec(msg="", level=logging.INFO, **extra):
    r = logging.LogRecord("snakemake", level, __file__, 1, msg, None, None)
    r.__dict__.update(extra)
    return r


def test_a_run_is_one_line_of_stages_then_a_line_per_stage_done(monkeypatch):
    h = handler(monkeypatch)
    stats = {"compile_kernels": 1, "simulate_rod": 2, "simulate_rod_long": 1, "analyse_experiment": 3, "fig5": 1,
             "total": 8}
    assert h.line(rec("Job stats: ...", event=LogEvent.RUN_INFO, stats=stats)) == (
        "8 jobs to run: compile 1, simulate 3, analyse 3, fig5 1")
    lines = []
    jobs = ["compile_kernels", "simulate_rod", "simulate_rod_long", "simulate_rod", "analyse_experiment",
            "analyse_experiment", "analyse_experiment", "fig5"]
    for i, rule in enumerate(jobs):
        assert h.line(rec(f"rule {rule}", event=LogEvent.JOB_INFO, jobid=i, rule_name=rule)) is None
        assert h.line(rec("", event=LogEvent.JOB_STARTED)) is None
        lines.append(h.line(rec(f"Finished jobid: {i} (Rule: {rule})", event=LogEvent.JOB_FINISHED, job_id=i)))
        assert h.line(rec("", event=LogEvent.PROGRESS, done=i + 1, total=8)) is None
    printed = [ln for ln in lines if ln]
    assert len(printed) == 3, printed  # simulate done, analyse done, all done (no line took EVERY_S)
    assert printed[0].endswith("4 of 8 jobs done; simulate: all 3; running: analyse 0/3, fig5 0/1")
    assert printed[1].endswith("7 of 8 jobs done; analyse: all 3; running: fig5 0/1")
    assert printed[2].endswith("8 of 8 jobs done") and printed[2].startswith("[0m")


def test_chatter_is_dropped_and_messages_warnings_and_failures_are_not(monkeypatch):
    h = handler(monkeypatch)
    for chatter in ("Select jobs to execute...", "Execute 2 jobs...", "Building DAG of jobs...",
                    "Using shell: /usr/bin/bash", "Provided cores: 2", "[Thu Dec 24 18:16:27 2026]", ""):
        assert h.line(rec(chatter)) is None, chatter
    assert h.line(rec("Nothing to be done (all requested files are present and up to date).")).startswith("Nothing")
    assert h.line(rec("damaged shard x: marked out of date", logging.WARNING)) == "damaged shard x: marked out of date"
    err = rec("Error in rule simulate_rod:", logging.ERROR, event=LogEvent.JOB_ERROR, rule_name="simulate_rod",
              jobid=3, rule_msg=None, input=[], output=["a"], log=["l"], conda_env=None, container_img=None,
              shellcmd=None, aux={}, indent=False)
    assert "simulate_rod" in h.line(err)
    # under --quiet (all): errors only, which Snakemake's own view does not print
    from snakemake.settings.enums import Quietness

    q = handler(monkeypatch, quiet=[Quietness.ALL])
    assert q.line(rec("Nothing to be done")) is None and q.line(rec("a warning", logging.WARNING)) is None
    assert q.line(rec("Exiting because a job execution failed.", logging.ERROR)) is not None
    assert not q.own.filter(rec("Exiting because a job execution failed.", logging.ERROR))


@pytest.mark.parametrize("how", ["dryrun", "full"])
def test_a_dry_run_or_the_full_view_is_snakemakes_own(monkeypatch, how):
    h = handler(monkeypatch, dryrun=how == "dryrun", full=how == "full")
    assert h.line(rec("Select jobs to execute...")) == "Select jobs to execute..."
    assert h.line(rec("Finished jobid: 1 (Rule: x)", event=LogEvent.JOB_FINISHED, job_id=1)).endswith("(Rule: x)")


_TOY = """
rule all:
    input: expand("out/{i}.txt", i=range(12))

rule make:
    output: "out/{i}.txt"
    shell: "test {wildcards.i} != 7 && touch {output}"
"""


def test_a_real_run_prints_a_short_view_and_a_failed_job_whole(tmp_path, monkeypatch):
    """Snakemake itself, with --logger replicate: 13 jobs in a few lines, and the failing job's error
    block and Snakemake's summary of the failure, which --quiet alone hides."""
    (tmp_path / "Snakefile").write_text(_TOY)
    env = {k: v for k, v in os.environ.items() if k != view.FULL_VIEW_ENV}
    base = [sys.executable, "-m", "snakemake", "-d", str(tmp_path), "-s", str(tmp_path / "Snakefile"), "--cores", "2"]
    r = subprocess.run(base + ["--logger", "replicate", "--keep-going"], capture_output=True, text=True, env=env,
                       cwd=tmp_path, timeout=120)
    out = (r.stdout + r.stderr).splitlines()
    assert r.returncode != 0
    assert out[0] == "13 jobs to run: make 12, all 1", out
    assert any("Error in rule make" in ln for ln in out) and any("output: out/7.txt" in ln for ln in out), out
    stood = r"\] \d+ of 13 jobs done; running: make \d+/12, all 0/1$"  # where the run stood when the job failed
    assert any(re.search(stood, ln) for ln in out), out
    assert not any(ln.startswith(("Select jobs", "rule make:", "Finished jobid", "Job stats")) for ln in out), out
    assert len(out) < 30, out
    q = subprocess.run(base + ["--logger", "replicate", "--quiet", "-f", "out/7.txt"], capture_output=True, text=True,
                       env=env, cwd=tmp_path, timeout=120)
    assert q.returncode != 0 and "Error in rule make" in q.stdout + q.stderr
    own = subprocess.run(base + ["--quiet", "-f", "out/7.txt"], capture_output=True, text=True, env=env, cwd=tmp_path,
                         timeout=120)
    assert own.returncode != 0 and "Error in rule make" not in own.stdout + own.stderr  # what --quiet hid


def test_the_workflow_profile_turns_it_on():
    profile = (ROOT / "profiles" / "default" / "config.yaml").read_text()
    assert "logger: [replicate]" in profile
    env = {k: v for k, v in os.environ.items() if k != view.FULL_VIEW_ENV}
    r = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "--list-rules"], cwd=ROOT,
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "Using workflow specific profile profiles/default" in r.stdout + r.stderr
