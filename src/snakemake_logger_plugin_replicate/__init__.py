"""A short progress view of a Snakemake run of this workflow: ``--logger replicate`` (issue 52).

``profiles/default/config.yaml`` (the workflow profile Snakemake reads by itself) turns it on, so a fresh
``snakemake --cores 2 fig5`` prints about ten lines where Snakemake's own view prints ~490 (every job's
rule block, "Select jobs to execute...", a timestamp and a progress line per job): one line with the jobs
to run by stage, one when a stage of several jobs is done, one at most every :data:`EVERY_S` seconds
between, and one at the end.  A stage is a rule name's first word (``simulate_rod_long``: simulate).

What it never hides: warnings and errors (a failed job's block, Snakemake's error summary), and the
workflow's own messages (a scenario's announcement, a damaged shard, "Nothing to be done").  Under
``--quiet`` (all) it prints errors only, where Snakemake's own view printed nothing, not even a failure.
A dry run, ``--verbose`` or ``--printshellcmds`` get Snakemake's own view unchanged, and so does every run
with ``REPLICATE_SNAKEMAKE_LOG=full`` in the environment (the tests that read job blocks of real runs set
it: tests/conftest.py) or ``--workflow-profile none`` on the command line.

Snakemake finds the plugin by its module name (``snakemake_logger_plugin_*`` on sys.path: the editable
install's src/); it uses Snakemake's own filter and formatter for every line it passes on.
"""
from __future__ import annotations

import logging
import os
import sys
import time
from collections import Counter

from snakemake_interface_logger_plugins.base import LogHandlerBase
from snakemake_interface_logger_plugins.common import LogEvent

#: Seconds between two progress lines while no stage ends.
EVERY_S = 30.0
#: The environment variable that asks for Snakemake's own view (value ``full``).
FULL_VIEW_ENV = "REPLICATE_SNAKEMAKE_LOG"
#: Snakemake's plain messages that say nothing a user acts on in this view (the scheduler's, the set-up's).
CHATTER = (
    "Select jobs to execute",
    "Execute ",
    "Assuming unrestricted shared filesystem",
    "Using shell:",
    "Provided cores:",
    "Rules claiming more threads",
    "Touching output file",
    "Building DAG of jobs",
    "Job stats:",
)
#: Snakemake's events this view summarises (the jobs' blocks and progress) or drops.
SUMMARISED = {
    LogEvent.JOB_INFO, LogEvent.JOB_STARTED, LogEvent.JOB_FINISHED, LogEvent.PROGRESS, LogEvent.RUN_INFO,
    LogEvent.SHELLCMD, LogEvent.GROUP_INFO, LogEvent.RESOURCES_INFO, LogEvent.WORKFLOW_STARTED,
}
#: Events shown whatever --quiet says.
FAILURES = {LogEvent.JOB_ERROR, LogEvent.GROUP_ERROR, LogEvent.ERROR}


def stage(rule: str) -> str:
    """A rule's stage: its name's first word (``simulate_rod_long`` -> ``simulate``; ``fig5`` -> ``fig5``)."""
    return rule.split("_")[0]


class LogHandler(LogHandlerBase):
    """The progress view (module docstring).  Its own filter: :meth:`line` decides what is printed."""

    def __post_init__(self) -> None:
        from snakemake.logging import DefaultFilter  # Snakemake's own view, for what this one passes on
        from snakemake.settings.enums import Quietness

        s = self.common_settings
        self.own = DefaultFilter(s.quiet, s.debug_dag, s.verbose, s.dryrun, s.printshellcmds)
        self.full = bool(s.dryrun or s.verbose or s.printshellcmds or os.environ.get(FULL_VIEW_ENV) == "full")
        self.quiet_all = Quietness.ALL in (s.quiet or ())
        self.stream = sys.stdout if s.stdout else sys.stderr
        self.t0 = self.last = time.monotonic()
        self.total: Counter = Counter()  # stage -> jobs to run (the latest job stats)
        self.done: Counter = Counter()   # stage -> jobs finished
        self.rule_of: dict = {}          # job id -> rule name (from the job's block)

    @property
    def writes_to_stream(self) -> bool:
        return True

    @property
    def writes_to_file(self) -> bool:
        return False

    @property
    def has_filter(self) -> bool:
        return True

    @property
    def has_formatter(self) -> bool:
        return False

    @property
    def needs_rulegraph(self) -> bool:
        return False

    def emit(self, record: logging.LogRecord) -> None:
        try:
            text = self.line(record)
            if text:
                self.stream.write(text + "\n")
                self.stream.flush()
        except Exception:  # a logger that fails must not stop the run (logging.Handler's contract)
            self.handleError(record)

    def line(self, record: logging.LogRecord) -> str | None:
        """What this view prints for ``record`` (None: nothing)."""
        event = getattr(record, "event", None)
        if self.full:
            return self.format(record) if self.own.filter(record) else None
        if event in FAILURES or record.levelno >= logging.ERROR:
            if event == LogEvent.JOB_ERROR and self.total and not self.quiet_all:  # where the run stood
                return self.progress(time.monotonic(), None, False) + "\n" + self.format(record)
            return self.format(record)
        if self.quiet_all:
            return None
        if event in SUMMARISED:
            return self.summarise(event, record)
        if record.levelno >= logging.WARNING:
            return self.format(record)
        msg = str(record.msg or "")
        if record.levelno < logging.INFO or not msg.strip() or msg.startswith(CHATTER) or msg.startswith("["):
            return None  # debug lines, blank lines, chatter and timestamps
        return self.format(record)

    def summarise(self, event, record) -> str | None:
        if event == LogEvent.JOB_INFO:
            self.rule_of[getattr(record, "jobid", None)] = getattr(record, "rule_name", "")
        elif event == LogEvent.RUN_INFO:
            stats = {k: v for k, v in (getattr(record, "stats", None) or {}).items() if k != "total"}
            new = Counter()
            for rule, n in stats.items():
                new[stage(rule)] += int(n)
            first = not self.total
            self.total = new + self.done if not first else new
            parts = ", ".join(f"{s} {n}" for s, n in self.total.items())
            return f"{sum(self.total.values())} jobs{' to run' if first else ' now'}: {parts}"
        elif event == LogEvent.JOB_FINISHED:
            rule = self.rule_of.get(getattr(record, "job_id", None)) or _rule_in(str(record.msg))
            s = stage(rule)
            self.done[s] += 1
            self.total[s] = max(self.total[s], self.done[s])
            now = time.monotonic()
            all_done = sum(self.done.values()) >= sum(self.total.values())
            if all_done or (self.done[s] == self.total[s] > 1) or now - self.last >= EVERY_S:
                self.last = now
                return self.progress(now, s if self.done[s] == self.total[s] > 1 else None, all_done)
        return None

    def progress(self, now: float, finished: str | None, all_done: bool) -> str:
        done, total = sum(self.done.values()), sum(self.total.values())
        head = f"[{_clock(now - self.t0)}] {done} of {total} jobs done"
        if all_done:
            return head
        if finished:
            head += f"; {finished}: all {self.total[finished]}"
        pending = [f"{s} {self.done[s]}/{n}" for s, n in self.total.items() if self.done[s] < n]
        return head + ("; running: " + ", ".join(pending[:4]) + (" ..." if len(pending) > 4 else "") if pending else "")


def _rule_in(msg: str) -> str:
    """The rule named in Snakemake's "Finished jobid: N (Rule: NAME)"."""
    return msg.rsplit("(Rule: ", 1)[-1].rstrip(")") if "(Rule: " in msg else "?"


def _clock(s: float) -> str:
    return f"{int(s // 60)}m{int(s % 60):02d}s"
