"""The reader-facing text (issue 25): a short README whose links resolve, a documentation site that
builds with every link checked, and source files that say what is, not which commit it came from."""

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: a commit hash: 7-40 hex digits with at least one letter and one digit (a decimal number is none)
HASH = re.compile(r"\b(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}\b")


def test_the_readme_is_short_and_its_links_resolve():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 150
    for head in (
        "## The result",
        "## Set up, build, test",
        "results/reports/index.html",
        "## Targets",
        "## Where the choices are declared",
        "## On a cluster",
        "CITATION.cff",
        "LICENSE",
        "Python",
    ):
        assert head in text, head
    links = re.findall(r"\]\(([^)#\s]+)", text)
    assert links and all((ROOT / link).exists() for link in links), [
        link for link in links if not (ROOT / link).exists()
    ]


def test_no_commit_hash_in_sources_workflow_config_or_readme():
    files = [
        *ROOT.glob("src/**/*.py"),
        *ROOT.glob("workflow/**/*"),
        ROOT / "config.yaml",
        ROOT / "README.md",
        ROOT / "Snakefile",
    ]
    found = [
        f"{f.relative_to(ROOT)}: {m.group(0)}"
        for f in files
        # the readings record is the one generated file committed on purpose (issue 37): its commits and
        # hashes are its provenance, checked against the checkout by tests/test_readings_record.py
        if f.is_file() and "__pycache__" not in f.parts and f.parent != ROOT / "workflow" / "records"
        for m in HASH.finditer(f.read_text(errors="replace"))
    ]
    assert not found, found
    assert HASH.search("fixed in f3b310a") and not HASH.search("seed 20260214")  # (the check can fail)


@pytest.mark.skipif(shutil.which("mkdocs") is None, reason="mkdocs is not installed")
def test_the_documentation_site_builds_strictly(tmp_path):
    r = subprocess.run(
        ["mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env=dict(os.environ, NO_MKDOCS_2_WARNING="1"),
        timeout=300,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    assert (tmp_path / "site" / "model" / "index.html").is_file()
