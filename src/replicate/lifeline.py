"""A job dies with the Snakemake process that started it.

Killed with SIGKILL, Snakemake runs no cleanup: its jobs (``script:`` runs ``python`` under a
shell) keep running and would later move their outputs into place over whatever a new run wrote
meanwhile.  ``PR_SET_PDEATHSIG`` on the job would fire when the *shell* dies, which outlives
Snakemake, so the job watches the Snakemake process itself:

- :func:`hold` finds the nearest ancestor whose command line runs Snakemake (the ``snakemake``
  script, ``python -m snakemake``; on Slurm the job step's own Snakemake) and starts a small
  watchdog process that polls it every :data:`POLL_S` seconds.  When that ancestor is gone (or its
  PID now belongs to another process: the start time is compared), the watchdog sends SIGKILL to
  the job.  A separate process, because a numba kernel holds the GIL for a whole call, so a thread
  of the job could not act until the call returned; SIGKILL needs no cooperation.
- :func:`alive` is asked by :func:`replicate.simio.atomic_write` right before a finished file is
  renamed into place, which closes the window between two polls for the one step that matters.

A job is held from its first line: importing :mod:`replicate` in a job's script calls
:func:`hold` (``replicate/__init__.py``), so a job that starts after its Snakemake died, whose
shell init has adopted, finds no Snakemake ancestor and is *orphaned*: :func:`alive` is False
from the start and it moves no file into place.  Linux only (``/proc``); elsewhere, and outside a
Snakemake job (a script run by hand, a test), both are no-ops and :func:`alive` is True.  The
temporary file a killed job leaves (``.name.*.part``) is removed by the next run's ``onstart``
hook (simio.remove_stale_parts).
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

#: Seconds between two looks of the watchdog at the Snakemake process (and at the job).
POLL_S = 0.5

_held: dict = {}


def proc_stat(pid: int) -> tuple[int, int] | None:
    """(parent PID, start time in clock ticks) of ``pid`` from /proc, or None if it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text[text.rindex(")") + 2:].split()  # the name in parentheses may hold spaces
    return int(fields[1]), int(fields[19])


def _runs_snakemake(pid: int) -> bool:
    try:
        argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
    except OSError:
        return False
    return any(os.path.basename(a.decode(errors="replace")).startswith("snakemake") for a in argv[:3])


def snakemake_ancestor(pid: int | None = None) -> tuple[int, int] | None:
    """(PID, start time) of the nearest ancestor of ``pid`` (default: this process) running Snakemake."""
    seen = set()
    st = proc_stat(pid or os.getpid())
    while st is not None and st[0] > 1 and st[0] not in seen:
        seen.add(st[0])
        if _runs_snakemake(st[0]):
            parent = proc_stat(st[0])
            return (st[0], parent[1]) if parent else None
        st = proc_stat(st[0])
    return None


def snakemake_job() -> bool:
    """True in a job's script started by Snakemake's ``script:`` directive, which defines the global
    ``snakemake`` (a ``snakemake.script.Snakemake``) in ``__main__`` before the script's first line."""
    main = sys.modules.get("__main__")
    return type(getattr(main, "snakemake", None)).__name__ == "Snakemake"


def alive() -> bool:
    """False once the Snakemake process this job was started by has died, and for a job that had
    none when it started (:func:`hold`: orphaned from the start); True outside a job."""
    if _held.get("orphan"):
        return False
    anc = _held.get("ancestor")
    if anc is None:
        return True
    st = proc_stat(anc[0])
    return st is not None and st[1] == anc[1]


_WATCHDOG = """
import os, signal, sys, time
from pathlib import Path
job, anc, start, poll = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
def start_of(pid):
    try:
        t = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    f = t[t.rindex(")") + 2:].split()
    return None if f[0] in ("Z", "X") else int(f[19])  # a zombie has finished: gone
job_start = start_of(job)
while start_of(job) == job_start:
    if start_of(anc) != start:
        os.kill(job, signal.SIGKILL)
        break
    time.sleep(poll)
"""


def hold() -> bool:
    """Tie this process's life to its Snakemake ancestor's (once per process).  True if one was found."""
    if "ancestor" in _held:
        return _held["ancestor"] is not None
    linux = sys.platform.startswith("linux")
    anc = snakemake_ancestor() if linux else None
    _held["ancestor"] = anc
    # a Snakemake job with no Snakemake above it started after its Snakemake died (its shell was
    # re-parented to init): orphaned from its first line, it writes nothing (alive() is False)
    _held["orphan"] = linux and anc is None and snakemake_job()
    if anc is not None:
        _held["watchdog"] = subprocess.Popen(
            [sys.executable, "-S", "-c", _WATCHDOG, str(os.getpid()), str(anc[0]), str(anc[1]), str(POLL_S)],
            # no pipe of the job's: a caller reading Snakemake's output never waits on the watchdog
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, close_fds=True,
            start_new_session=True)
    return anc is not None


def holder() -> int | None:
    """PID of the Snakemake process this job dies with (None: none, or :func:`hold` not called)."""
    anc = _held.get("ancestor")
    return anc[0] if anc else None


class Orphaned(RuntimeError):
    """The Snakemake process that started this job is gone: its output must not be moved into place."""
