"""Bad-input suite: every case under tests/bad_inputs/ is refused up front.

Each ``tests/bad_inputs/NN_name.yaml`` is an override file exactly as a user would pass it
(``snakemake --configfile config.yaml tests/tiny.yaml tests/bad_inputs/NN_name.yaml``); its
``# expect:`` comment lines are the words the refusal must contain (the key, the value and what is
allowed).  For every case the real command line is run, with a real target (``all_figures``, not a
dry run), and the test asserts: a non-zero exit, every expected phrase, no Python ``Traceback``, no
job started (no rule in the log, no ``results/`` folder).

The cases run two at a time, each in a forked child of one process that imported Snakemake once
(``tests/refusals.py``: the same ``snakemake.cli.main`` the ``snakemake`` command calls).
``python tests/test_bad_inputs.py`` prints the tally for a closing note.
"""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tempfile
from functools import lru_cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CASES = sorted((ROOT / "tests" / "bad_inputs").glob("*.yaml"))


def expected(case: Path) -> list[str]:
    return [m.group(1).strip() for m in re.finditer(r"^# expect: (.+)$", case.read_text(), re.M)]


OUTSIDE: dict = {}


def _outside_paths(work: Path | None = None) -> list[Path]:
    """Every path outside the repository (and outside ``work``, the suite's folder) that a case names
    (a name or path with '..' or a leading '/'), resolved from the places a name becomes a path: the
    working directory (the repository, and the case's own under ``work``), results/, results/sim/
    and results/scenarios/."""
    out = set()
    for case in CASES:
        roots = [ROOT] + ([work / case.stem] if work else [])
        for m in re.finditer(r"(?<![\w.])((?:\.\./)+[\w./-]*|/(?:tmp|etc|var|home)/[\w./-]*)", case.read_text()):
            s = m.group(1)
            for base in [r / sub for r in roots for sub in ("", "results", "results/sim", "results/scenarios")]:
                for cand in (s, s + ".npz", s + ".json", s + ".yaml"):
                    p = Path(os.path.normpath(base / cand))
                    inside = [r for r in [ROOT] + ([work] if work else []) if p == r or r in p.parents]
                    if not inside and str(p) not in ("/", "/tmp", "/etc", "/var", "/home"):
                        out.add(p)
    return sorted(out)


@lru_cache(maxsize=1)
def outcomes() -> dict:
    """case file name -> {"rc", "out", "results", "jobs"}: the real command line per case (tests/refusals.py)."""
    with tempfile.TemporaryDirectory() as d:
        named = _outside_paths(Path(d))
        escapes = [p for p in named if p.exists()]  # already there: not the suite's doing
        r = subprocess.run([sys.executable, str(ROOT / "tests" / "refusals.py"), d, *map(str, CASES)],
                           capture_output=True, text=True, timeout=600, cwd=ROOT)
        # the sentinel: each case ran in d/<case>/ (its --directory); anything else written under d
        # came from a path that left its working directory
        stray = sorted(
            str(p.relative_to(d))
            for p in Path(d).rglob("*")
            if not (p.suffix == ".log" and p.parent == Path(d))
            and p.relative_to(d).parts[0] + ".yaml" not in {c.name for c in CASES}
        )
        stray += sorted(str(p.relative_to(d)) for p in Path(d).glob("*/*")
                        if p.name not in (".snakemake",) and p.parent.name + ".yaml" in {c.name for c in CASES})
    assert r.returncode == 0, r.stderr[-3000:]
    OUTSIDE["stray"] = stray
    OUTSIDE["named"] = named
    OUTSIDE["written"] = [str(p) for p in named if p.exists() and p not in escapes]
    rows = {}
    for line in r.stdout.splitlines():
        o = json.loads(line)
        o["jobs"] = re.findall(r"^(?:local)?rule (\w+):", o["out"], re.M)
        rows[o.pop("case")] = o
    assert sorted(rows) == [c.name for c in CASES]
    return rows


def test_every_case_states_what_its_refusal_must_say():
    assert len(CASES) >= 50
    for case in CASES:
        assert len(expected(case)) >= 2, f"{case.name}: give at least the key and what is allowed as '# expect:' lines"


@pytest.mark.parametrize("case", CASES, ids=[c.stem for c in CASES])
def test_bad_input_is_refused_before_any_job(case):
    o = outcomes()[case.name]
    assert o["rc"] != 0, o["out"][-2000:]
    for words in expected(case):
        assert words in o["out"], f"missing {words!r} in:\n{o['out'][-2000:]}"
    assert "Traceback" not in o["out"], o["out"][-3000:]
    assert not o["jobs"] and not o["results"], f"jobs started: {o['jobs']}"


def test_nothing_is_written_outside_the_repository():
    """Issue 27, item 1: no case writes outside its working directory (the sentinel: the suite's
    temporary folder holds only the cases' folders and logs), nor at any path outside the repository
    that a case names (/tmp/relpwn_rigid and the like, checked before and after)."""
    outcomes()
    assert len(OUTSIDE["named"]) >= 20, "the cases name no path outside the repository: the check would check nothing"
    assert not OUTSIDE["stray"], f"written outside the cases' working directories: {OUTSIDE['stray'][:20]}"
    assert not OUTSIDE["written"], f"written outside the repository: {OUTSIDE['written']}"


def test_the_checker_agrees_with_the_workflow_on_every_case():
    """Issue 27, item 7: ``python -m replicate.checker`` (checker.main, the same checks as the workflow's
    parse: checker.resolve_all) refuses every case with the same words and no traceback.  Where
    Snakemake words a refusal itself (a YAML syntax error in a --configfile), the case's ``# checker:``
    lines give the checker's words instead."""
    import contextlib
    import io

    from replicate import checker

    wrong = []
    for case in CASES:
        words = [m.group(1).strip() for m in re.finditer(r"^# checker: (.+)$", case.read_text(), re.M)] or expected(
            case
        )
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(err):
            rc = checker.main([str(ROOT / "tests" / "tiny.yaml"), str(case)])
        missing = [w for w in words if w not in err.getvalue()]
        if rc != 1 or missing or "Traceback" in err.getvalue():
            wrong.append(f"{case.name}: rc {rc}, missing {missing}: {err.getvalue()[-500:]}")
    assert not wrong, "\n".join(wrong)
    assert checker.main([str(ROOT / "tests" / "tiny.yaml")]) == 0  # (the check can pass)


def tally() -> str:
    rows = outcomes()
    refused = sum(
        o["rc"] != 0 and all(w in o["out"] for w in expected(ROOT / "tests" / "bad_inputs" / n))
        for n, o in rows.items()
    )
    tb = sum("Traceback" in o["out"] for o in rows.values())
    started = sum(bool(o["jobs"] or o["results"]) for o in rows.values())
    return (
        f"bad inputs tried: {len(rows)}, refused clearly: {refused}, tracebacks: {tb}, jobs wrongly started: {started}"
    )


if __name__ == "__main__":
    print(tally())
    for n, o in outcomes().items():
        missing = [w for w in expected(ROOT / "tests" / "bad_inputs" / n) if w not in o["out"]]
        if o["rc"] == 0 or missing or "Traceback" in o["out"] or o["jobs"]:
            print(f"--- {n}: rc={o['rc']} missing={missing} jobs={o['jobs']}\n{o['out'][-1500:]}")
