"""Style: ruff (pyflakes, pycodestyle errors, import order; pyproject.toml) and snakefmt clean, and
`snakemake --lint` raises nothing but the conda/container lint (this workflow is pip-only: README)."""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def run(*cmd):
    return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=300)


def test_ruff_is_clean():
    r = run(str(BIN / "ruff"), "check", "src", "tests", "workflow/scripts", "notebooks")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-1000:]


def test_snakefmt_is_clean():
    r = run(str(BIN / "snakefmt"), "--check", "Snakefile", "workflow/rules")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]


def test_snakemake_lint_only_asks_for_conda():
    r = run(sys.executable, "-m", "snakemake", "--lint", "--configfile", str(ROOT / "config.yaml"), str(ROOT / "tests" / "tiny.yaml"))
    lints = set(re.findall(r"^    \* (.+?):?$", r.stdout + r.stderr, re.M))
    assert lints <= {"Specify a conda environment or container for each rule."}, lints
