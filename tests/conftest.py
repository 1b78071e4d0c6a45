"""Shared test plumbing: building this checkout's results once, and how pytest-xdist splits the suite.

`pytest` runs on two workers (``-n 2 --dist loadgroup --no-loadscope-reorder`` in pyproject.toml; ``-n 0`` for
one process).  Every test is put in a group, its module's, so that a module-scoped fixture (the tiny
workflow ``built`` in test_workflow.py, the browser's pages) runs once, on one worker; the two tests that
build a copy of the workflow have a group each, so they run beside ``built`` instead of after it.  The
groups that take longest are collected first, and xdist hands groups out in collection order (longest
first is the usual greedy schedule).  ``--no-loadscope-reorder`` keeps that order: by default xdist sorts the
groups by their number of tests, which put the groups of one long test each (the workflow copies) last,
after every short parametrised module, and left one worker idle while they ran.
"""

import fcntl
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# The Snakemake runs of the tests print Snakemake's own view (every job's block), not the short progress
# view profiles/default turns on (snakemake_logger_plugin_replicate): tests read which rules ran from
# those blocks.  tests/test_logger.py unsets it where it checks the short view itself.
os.environ.setdefault("REPLICATE_SNAKEMAKE_LOG", "full")

#: groups that take longest, in that order (seconds of setup, call and teardown measured with
#: ``pytest --durations=0`` on the 2-core VM, two workers, nothing beside: docs/performance.md, 2026-12-25)
FIRST = (
    "test_scenarios",  # 118
    "test_workflow",  # 91 (the tiny workflow `built` and the tests on it)
    "test_readings",  # 89
    "test_kinematic_limits",  # 84
    "workflow_copy",  # 67
    "workflow_toy",  # 64
    "test_numba_cache",  # 55
    "test_bad_inputs",  # 45
    "test_config",  # 29
    "test_docs",  # 28
    "test_reference",  # 28
    "test_reports_browser",  # 27
    "test_profiles",  # 23
    "test_config_properties",  # 18
    "test_invariants",  # 15
    "test_bench",  # 15
    "test_logger",  # 14
    "bad_inputs_checker",  # 14
)


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    for item in items:
        group = (
            "workflow_copy"
            if item.name.startswith("test_plot_only_change")
            else "workflow_toy"
            if item.name.startswith("test_a_toy_figure_builds_under_every_declared_scenario")
            # the checker's side of the bad inputs beside their Snakemake side, on the other worker (issue 52)
            else "bad_inputs_checker"
            if item.name.startswith("test_the_checker_agrees_with_the_workflow")
            else item.module.__name__.rsplit(".", 1)[-1]
        )
        item.add_marker(pytest.mark.xdist_group(group))
    rank = {g: k for k, g in enumerate(FIRST)}

    def key(item):
        g = next(item.iter_markers("xdist_group")).args[0]
        return rank.get(g, len(FIRST))

    items.sort(key=key)  # stable: the order within a group and among the rest is pytest's


def build_in_checkout(*targets: str, timeout: int = 3600) -> subprocess.CompletedProcess:
    """``snakemake --cores 2 TARGETS`` in this checkout, one worker at a time.

    Fixtures of several modules bring results/ up to date (the scorecard, the reports); with two
    workers they could start at once, and the second Snakemake would find the directory locked.
    An exclusive lock on results/.pytest-build.lock serialises them: the second then finds
    everything up to date.
    """
    lock = ROOT / "results" / ".pytest-build.lock"
    lock.parent.mkdir(parents=True, exist_ok=True)
    with open(lock, "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            return subprocess.run(
                [sys.executable, "-m", "snakemake", "--cores", "2", *targets, "--quiet"],
                cwd=ROOT,
                capture_output=True,
                text=True,
                timeout=timeout,
            )
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def copy_checkout(dest: Path) -> Path:
    """A copy of this checkout's tracked tree at ``dest``, as a user's fresh copy: no venv, results, Snakemake
    state, git history or bytecode.

    Numba's cache files (``*.nbi``/``*.nbc`` in ``__pycache__``) come along: they are keyed by each source file's
    modification time and size, which the copy keeps (``copy2``), so the copy loads the kernels this checkout
    compiled from the same source (1 s) instead of compiling them again (29 s on the 2-core VM); a source file
    the copy changes is compiled again, as anywhere.  What the copies test (which rules rerun, which package a job
    imports, what a new figure needs) does not depend on where the kernels' machine code comes from; compiling
    into an empty cache is tests/test_numba_cache.py's.
    """
    ignore = shutil.ignore_patterns(
        ".venv", "venv", "results", ".snakemake", ".git", "*.pyc", "*.egg-info", ".pytest_cache", ".ruff_cache"
    )
    shutil.copytree(ROOT, dest, ignore=ignore)
    return dest
