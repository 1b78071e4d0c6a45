"""A job dies with its Snakemake (replicate.lifeline; issue 27, item 2: the orphan-overwrite fault).

The fault: Snakemake killed with SIGKILL leaves its jobs running, and they later rename their
outputs over what a new run wrote.  These tests build the same process tree as a ``script:`` job
(a process whose command line runs ``snakemake``, a shell under it, a Python job under that) and
kill the top with SIGKILL.
"""
from __future__ import annotations

import json
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from replicate import lifeline, simio

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="replicate.lifeline reads /proc")


def _wait_for(pred, timeout):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if pred():
            return True
        time.sleep(0.05)
    return pred()


def _gone(pid):
    st = lifeline.proc_stat(pid)
    if st is None:
        return True
    return Path(f"/proc/{pid}/stat").read_text().split(") ")[1][0] == "Z"


def test_a_killed_snakemakes_late_writer_writes_nothing(tmp_path):
    out, ready = tmp_path / "shard0.npz", tmp_path / "ready.json"
    job = tmp_path / "job.py"
    job.write_text(textwrap.dedent(f"""
        import json, os, sys, time
        sys.path.insert(0, {str(ROOT / 'src')!r})
        from replicate import lifeline, simio
        def writer(tmp):
            with open({str(ready)!r}, "w") as f:
                json.dump({{"pid": os.getpid(), "held": lifeline.hold(), "ancestor": lifeline._held["ancestor"]}}, f)
            time.sleep(30)  # a long simulation, finishing after the run was killed
            open(tmp, "w").write("a late shard")
        simio.atomic_write({str(out)!r}, writer)
    """))
    fake = tmp_path / "snakemake"  # the command line of the `snakemake` script: python .../snakemake ...
    fake.write_text(textwrap.dedent(f"""
        import subprocess, sys
        subprocess.run(["/bin/sh", "-c", "{sys.executable} {job}"])
    """))
    top = subprocess.Popen([sys.executable, str(fake), "--cores", "1"])
    try:
        assert _wait_for(lambda: ready.is_file() and ready.stat().st_size > 0, 60), "the job never started"
        time.sleep(0.1)
        info = json.loads(ready.read_text())
        assert info["held"] and info["ancestor"][0] == top.pid, info
        top.send_signal(signal.SIGKILL)
        top.wait()
        assert _wait_for(lambda: _gone(info["pid"]), 10 * lifeline.POLL_S + 5), "the job outlived its Snakemake"
        time.sleep(2 * lifeline.POLL_S)
        assert not out.exists()
    finally:
        if top.poll() is None:
            top.kill()


def test_a_job_of_a_live_snakemake_is_left_alone(tmp_path):
    """The watchdog does not fire while its Snakemake lives, and ends with the job."""
    out = tmp_path / "done.txt"
    job = tmp_path / "job.py"
    job.write_text(textwrap.dedent(f"""
        import sys, time
        sys.path.insert(0, {str(ROOT / 'src')!r})
        from replicate import lifeline, simio
        assert lifeline.hold()
        time.sleep(4 * lifeline.POLL_S)
        simio.save_text({str(out)!r}, "ok")
        print(lifeline._held["watchdog"].pid)
    """))
    fake = tmp_path / "snakemake"
    fake.write_text(
        f"import subprocess, sys\nsys.exit(subprocess.run(['/bin/sh', '-c', '{sys.executable} {job}']).returncode)\n"
    )
    r = subprocess.run([sys.executable, str(fake)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert out.read_text() == "ok"
    dog = int(r.stdout.split()[-1])
    assert _wait_for(lambda: _gone(dog), 10 * lifeline.POLL_S + 5), "the watchdog outlived its job"


def test_an_orphan_does_not_move_its_file_into_place(tmp_path, monkeypatch):
    """The check before the rename: a job whose Snakemake is gone raises and leaves nothing behind."""
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    start = lifeline.proc_stat(dead.pid)[1]
    dead.wait()
    monkeypatch.setitem(lifeline._held, "ancestor", (dead.pid, start))
    out = tmp_path / "metrics.json"
    with pytest.raises(lifeline.Orphaned, match="not moved into place"):
        simio.save_json(out, {"a": 1})
    assert list(tmp_path.iterdir()) == []


def test_no_snakemake_ancestor_no_watchdog():
    """pytest is not run by Snakemake: nothing is watched and writing works."""
    assert lifeline.snakemake_ancestor() is None
    assert lifeline.alive()


def test_a_job_started_after_its_snakemake_died_writes_nothing(tmp_path):
    """Issue 39, item 6: a job's script (Snakemake's ``snakemake`` global defined in __main__) with no
    Snakemake ancestor -- its Snakemake died before it started, init adopted its shell -- is orphaned
    from its first line (importing replicate holds it), so it moves no file into place."""
    out = tmp_path / "out.json"
    script = (
        "import snakemake\n"
        "class Snakemake: pass\n"
        "snakemake = Snakemake()\n"  # what Snakemake's script preamble defines
        "from replicate import lifeline, simio\n"
        "assert lifeline.snakemake_job() and not lifeline.alive()\n"
        f"simio.save_json({str(out)!r}, {{'a': 1}})\n"
    )
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode != 0 and "Orphaned" in r.stderr and "not moved into place" in r.stderr, r.stderr
    assert not out.exists() and not list(tmp_path.glob(".*.part"))
    # the same script without the job's global (run by hand) writes
    by_hand = script.replace("snakemake = Snakemake()\n", "").replace(
        "assert lifeline.snakemake_job() and not lifeline.alive()\n", "")
    r = subprocess.run([sys.executable, "-c", by_hand], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0 and out.exists(), r.stderr
