"""What the readings record's numbers depend on, as files (replicate.records.record's fingerprints; issue 50).

The record's family part is fingerprinted by the whole configuration and by :func:`build_files`: the workflow's
rules, schemas and protocols whole, the Snakefile and the paper's values, and of the code what makes or feeds the
numbers the record compares (:func:`number_code`), not the code that only draws, renders or reports.
tests/test_readings_record.py checks that narrowing against the rule files.  :func:`uncommitted` says which of
these paths git has not committed (a rerun at HEAD would not see them).
"""
from __future__ import annotations

from pathlib import Path

from .. import provenance

REPO = provenance.PACKAGE.parents[1]

#: the workflow scripts of the search; the record's sources_hash covers them and what they import
SCRIPTS = (
    "readings_screen.py",
    "readings_topup.py",
    "readings_rescreen.py",
    "readings_calibrated.py",
    "readings_refine.py",
    "readings_refine_more.py",
    "readings.py",
    "coarse_step.py",
)
#: what a whole build of a scenario reads that its numbers depend on (replicate.records.families): the
#: workflow's rules, schemas and protocols whole, and of the code (:func:`number_code`) what makes or feeds
#: the numbers the record compares; with the whole configuration (build_config_hash)
BUILD_TREES = ("workflow/rules", "workflow/schemas", "protocols")
BUILD_FILES = ("Snakefile", "workflow/paper_values.yaml")
BUILD_SUFFIXES = (".py", ".smk", ".yaml", ".json", ".j2")
#: the workflow scripts whose outputs are, or feed, what the record holds and verify compares (the screens,
#: the coarse-step scan, the family scenarios' metrics and scorecards).  Every other script draws, renders or
#: reports (figures, movies, the article, the index, a scenario's overrides file, this check):
#: tests/test_readings_record.py reads the rule files and fails where one of those writes anything else
NUMBER_SCRIPTS = ("compile_kernels.py", "simulate.py", "simulate_batch.py", "analyse.py", "analyse_batch.py",
                  "measure.py", "scorecard.py", "sensitivity.py", "sensitivity_point.py", *SCRIPTS)
#: the package's folders whose modules a job may import by name at run time (importlib), not seen by the
#: import closure: the figures' measurements (replicate.figures.registry)
NUMBER_TREES = ("src/replicate/figures",)


def _rule_imports(repo: Path) -> list[str]:
    """The package's modules the Snakefile and the rule files import (they plan the runs)."""
    import ast
    import re

    names = []
    for f in [repo / "Snakefile", *sorted((repo / "workflow" / "rules").glob("*.smk"))]:
        for line in f.read_text().splitlines():
            if re.match(r"\s*(from replicate[\w.]* import |import replicate)", line):
                node = ast.parse(line.strip()).body[0]
                if isinstance(node, ast.ImportFrom):
                    names += [node.module] + [f"{node.module}.{a.name}" for a in node.names]
                else:
                    names += [a.name for a in node.names]
    return names


def number_code(repo: Path | None = None) -> set[Path]:
    """The code the record's numbers depend on, as files of ``repo`` (default this checkout): the closure of
    imports (replicate.provenance.sources) of :data:`NUMBER_SCRIPTS`, of :data:`NUMBER_TREES`' modules and of
    the modules the rule files import, with those files.  The drawings, the article, the typesetting, the
    reports, the movies' frames, dev/ and this check are not in it, unless something in it imports them."""
    repo = REPO if repo is None else repo
    starts = [REPO / "workflow" / "scripts" / s for s in NUMBER_SCRIPTS]
    starts += sorted(f for d in NUMBER_TREES for f in (REPO / d).glob("*.py"))
    starts += [f for f in (provenance.module_file(m) for m in _rule_imports(REPO)) if f is not None]
    found = {Path(p).resolve() for p in provenance.sources(*starts)} | {f.resolve() for f in starts}
    return {repo / f.relative_to(REPO.resolve()) for f in found}


def _tracked(repo: Path) -> set[Path] | None:
    """The files git tracks in ``repo`` (None outside git): a scratch file nobody committed is no part of what
    a commit builds, and verify's clean-tree check does not see it either (issue 51)."""
    import subprocess

    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=repo, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    return {repo / p for p in out.decode().split("\0") if p}


def build_files(repo: Path | None = None) -> list[Path]:
    """What the family part's sources_hash covers (git-tracked files only): :data:`BUILD_FILES`, the files of
    :data:`BUILD_TREES` and :func:`number_code`."""
    repo = REPO if repo is None else repo
    tracked = _tracked(repo)
    out = {repo / f for f in BUILD_FILES} | {f for f in number_code(repo) if tracked is None or f in tracked}
    for d in BUILD_TREES:
        out |= {f for f in (repo / d).rglob("*")
                if f.is_file() and f.suffix in BUILD_SUFFIXES and "__pycache__" not in f.parts
                and (tracked is None or f in tracked)}
    return sorted(out)


def uncommitted(repo: Path | None = None) -> list[str]:
    """The fingerprinted paths (the build's trees and files, config.yaml) with changes git has not committed:
    what a rerun at HEAD would not see (replicate.records.verify.check).  Empty outside git too."""
    import subprocess

    repo = REPO if repo is None else repo
    paths = [*BUILD_TREES, *BUILD_FILES, "config.yaml", "src/replicate", "workflow/scripts"]
    try:
        out = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", *paths], cwd=repo,
                             capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return []
    return [line[3:] for line in out.splitlines() if line.strip()]
