"""Style: ruff (pyflakes, pycodestyle errors, import order; pyproject.toml) and snakefmt clean, and
`snakemake --lint` raises nothing but the conda/container lint (this workflow is pip-only: docs/development.md)."""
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
    r = run(
        sys.executable,
        "-m",
        "snakemake",
        "--lint",
        "--configfile",
        str(ROOT / "config.yaml"),
        str(ROOT / "tests" / "tiny.yaml"),
    )
    lints = set(re.findall(r"^    \* (.+?):?$", r.stdout + r.stderr, re.M))
    assert lints <= {"Specify a conda environment or container for each rule."}, lints


def test_modules_and_functions_stay_small():
    """Issue 26: no module of src/ over 600 lines, no function over 120 (issue 50: the lane kernel, the
    one exception until then, is split into its stages)."""
    import ast

    src = Path(__file__).resolve().parents[1] / "src"
    long_modules, long_functions = [], []
    for path in src.rglob("*.py"):
        text = path.read_text()
        if len(text.splitlines()) > 600:
            long_modules.append(str(path.relative_to(src)))
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                start = node.decorator_list[0].lineno if node.decorator_list else node.lineno
                if node.end_lineno - start + 1 > 120:
                    long_functions.append(f"{path.relative_to(src)}:{node.name}")
    assert not long_modules and not long_functions, (long_modules, long_functions)


def test_the_lane_kernel_is_narrow():
    """Issue 50, item 6: ``advance_lanes`` takes at most 10 arguments (the chamber, the draws and the record
    in named tuples), and the kernels index the lane state by its named rows (dynamics.model.S_X ... S_MB),
    never by a bare number."""
    import inspect
    import re

    from replicate.dynamics import lanes

    assert len(inspect.signature(lanes.advance_lanes.py_func).parameters) <= 10
    assert len(inspect.signature(lanes.advance_points.py_func).parameters) <= 10
    dyn = Path(__file__).resolve().parents[1] / "src" / "replicate" / "dynamics"
    bare = [f"{f.name}:{i}" for f in sorted(dyn.glob("*.py")) for i, line in enumerate(f.read_text().splitlines(), 1)
            if re.search(r"\bS(_view)?\[\d", line)]
    assert not bare, bare
    assert re.search(r"\bS(_view)?\[\d", "x = S[4, i]")  # (the check can fail)
