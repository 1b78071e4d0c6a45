"""Run Snakemake's command line once per bad-input case, cheaply (used by test_bad_inputs.py).

``python tests/refusals.py WORKDIR CASE.yaml ...`` calls ``snakemake.cli.main`` -- the function the
``snakemake`` command runs -- with ``--cores 1 all_figures --configfile config.yaml tests/tiny.yaml
CASE.yaml`` in a forked child per case, each in its own empty working directory under WORKDIR, two
children at a time.  Snakemake and the package are imported once, before the forks: the import is
about 0.6 s of the 1.1 s a refusal takes in a fresh process.  Each child's stdout and stderr go to a
file; one JSON line per case is printed: {"case", "rc", "out", "results"}.
"""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))  # what workflow/rules/package.smk does, so the import is shared

# imported once for every child: Snakemake's CLI, the package's planner and checker, which every case's parse
# runs (common.smk), and what Snakemake imports on its first source file (sourcecache.parse_uri: smart_open,
# requests: ~0.15 s of a refusal) and on its storage settings
import smart_open  # noqa: E402,F401
import snakemake.cli  # noqa: E402
import snakemake.storage  # noqa: E402,F401

from replicate import checker, config, figures, geometry, plan, plan_cache, workflow_plan  # noqa: E402,F401

# Snakemake's command-line parser collects its plugins (executors, storage, reports, ...: ~0.4 s of a 1.2 s
# refusal): once here, before the forks, so that every child finds them collected (issue 52, item 10)
snakemake.cli.get_argument_parser()

# Every case reads config.yaml and tests/tiny.yaml again through Snakemake's config loader (yte and PyYAML in pure
# Python: ~0.25 s of a refusal): parsed once here, each child gets its own copy; the case's own file is read
# as Snakemake reads it, by the loader itself
import copy  # noqa: E402

import snakemake.common.configfile as _configfile  # noqa: E402

_SHARED = {str(ROOT / "config.yaml"), str(ROOT / "tests" / "tiny.yaml")}
_load = _configfile._load_configfile
_parsed = {f: _load(f) for f in _SHARED}


def _load_shared(configpath_or_obj, filetype="Config"):
    key = str(configpath_or_obj)
    return copy.deepcopy(_parsed[key]) if key in _parsed else _load(configpath_or_obj, filetype)


_configfile._load_configfile = _load_shared


def _child(case: Path, workdir: Path, log: Path) -> None:
    fd = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    argv = ["-s", str(ROOT / "Snakefile"), "--directory", str(workdir), "--cores", "1", "all_figures",
            "--configfile", str(ROOT / "config.yaml"), str(ROOT / "tests" / "tiny.yaml"), str(case)]
    code = 0
    try:
        snakemake.cli.main(argv)
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else 1
    except BaseException:  # noqa: BLE001 -- reported as a traceback, which the test refuses
        import traceback

        traceback.print_exc()
        code = 99
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def main(workdir: str, cases: list[str], parallel: int = 2) -> None:
    todo = [Path(c) for c in cases]
    running: dict[int, tuple[Path, Path, Path]] = {}
    while todo or running:
        while todo and len(running) < parallel:
            case = todo.pop(0)
            wd = Path(workdir) / case.stem
            wd.mkdir(parents=True)
            log = Path(workdir) / f"{case.stem}.log"
            pid = os.fork()
            if pid == 0:
                _child(case, wd, log)
            running[pid] = (case, wd, log)
        pid, status = os.wait()
        case, wd, log = running.pop(pid)
        rc = os.waitstatus_to_exitcode(status)
        print(json.dumps({"case": case.name, "rc": rc, "out": log.read_text(errors="replace"),
                          "results": (wd / "results").exists()}), flush=True)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
