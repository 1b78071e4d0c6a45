"""The workflow's plan, kept between Snakemake's parses (issue 53): every parse of the workflow (a dry run,
a build's main process, a job's own parse) builds the same :class:`~replicate.workflow_plan.WorkflowPlan`
from the same inputs, and the build, with the import graph the rules' inputs are read from, was most of a
dry run's own time.  :func:`load_or_build` reads it from ``.snakemake/replicate-plans/<key>.pickle`` in
the working directory where one was built from exactly these inputs, else builds it and writes it there.

The key (:func:`key`) is the SHA-256 of everything :func:`replicate.workflow_plan.build` reads: the
merged config, the command line's --config values and argv, the checkout, the bytes of every source
file of the package and of the rules' scripts (the code that plans, and the import graph the rules'
inputs follow), config.yaml, the schemas, workflow/paper_values.yaml, every file under protocols/ and
every declared scenario's file, and the state (size, mtime) of the readings search's checkpoint outputs,
which the plan reads when they exist.  A change to any of them is another key; a config that is refused
is never written (build raises before).  A damaged or unreadable entry is built again; an entry is
written whole or not at all (a temporary file renamed); the newest :data:`KEEP` entries are kept.
"""
from __future__ import annotations

import copyreg
import hashlib
import os
import pickle
import sys
import tempfile
from pathlib import Path
from types import MappingProxyType

from . import provenance, workflow_plan
from .base import read_yaml

#: where the entries live, relative to the working directory (beside Snakemake's own .snakemake/)
FOLDER = Path(".snakemake") / "replicate-plans"
#: entries kept (the newest by time of writing): each a few MB
KEEP = 12
#: bumped when the entry's layout changes
FORMAT = 1


def _files(base: Path, config: dict) -> list[Path]:
    """The files the plan is made from (their bytes enter the key), sorted."""
    found = set(provenance.PACKAGE.rglob("*.py")) | set((base / "workflow" / "scripts").glob("*.py"))
    found |= {p for p in (base / "workflow" / "schemas").rglob("*") if p.is_file()}
    found |= {p for p in (base / "protocols").rglob("*") if p.is_file()}
    found |= {base / "config.yaml", base / "workflow" / "paper_values.yaml"}
    declared = dict((read_yaml(base / "config.yaml") or {}).get("scenarios") or {}, **(config.get("scenarios") or {}))
    found |= {base / str(p) for p in declared.values()}
    return sorted(p for p in found if "__pycache__" not in p.parts)


def key(config: dict, basedir, argv=(), config_args=()) -> str:
    """The digest of every input of the plan (the module's docstring lists them)."""
    base = Path(basedir).resolve()
    h = hashlib.sha256()
    # repr, not JSON: a config may hold keys of mixed types (a chamber named 40 beside one named "square40",
    # which the checker refuses by name), and repr tells 1, 1.0, True and "1" apart; the same content in
    # another order is another key (an entry built again, never a wrong one)
    head = (FORMAT, sys.version, str(base), str(provenance.PACKAGE), config, list(argv), list(config_args))
    h.update(repr(head).encode())
    for p in _files(base, config):
        h.update(str(p).encode() + b"\0")
        h.update(p.read_bytes() if p.is_file() else b"<missing>")
        h.update(b"\0")
    for path, _ in workflow_plan.CHECKPOINTS:
        st = os.stat(path) if os.path.exists(path) else None
        h.update(repr(None if st is None else (st.st_size, st.st_mtime_ns)).encode())
    return h.hexdigest()[:32]


def _proxy(d: dict) -> MappingProxyType:
    return MappingProxyType(d)


class _Pickler(pickle.Pickler):
    # the plan's read-only mappings are written as dicts and read back read-only
    dispatch_table = {**copyreg.dispatch_table, MappingProxyType: lambda m: (_proxy, (dict(m),))}


def _import_graph(base: Path) -> dict:
    """file -> the package's modules it imports, for every source file of the package and every script."""
    files = list(provenance.PACKAGE.rglob("*.py")) + list((base / "workflow" / "scripts").glob("*.py"))
    return {str(f.resolve()): provenance.imports_of(f) for f in files if "__pycache__" not in f.parts}


def _write(path: Path, entry: tuple) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".pickle")
    try:
        with os.fdopen(fd, "wb") as fh:
            _Pickler(fh, protocol=pickle.HIGHEST_PROTOCOL).dump(entry)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    old = sorted(path.parent.glob("*.pickle"), key=lambda p: p.stat().st_mtime_ns, reverse=True)[KEEP:]
    for p in old:
        p.unlink(missing_ok=True)


def load_or_build(config: dict, basedir, argv=(), config_args=()) -> workflow_plan.WorkflowPlan:
    """The plan of these inputs: read from its entry where one exists and reads whole, else built
    (replicate.workflow_plan.build, which raises ConfigError for a refused config) and written.  The
    entry also holds the import graph of the package's files, which replicate.provenance then reads
    instead of parsing every file again."""
    base = Path(basedir).resolve()
    try:
        path = FOLDER / f"{key(config, base, argv, config_args)}.pickle"
    except Exception:  # inputs the key cannot read (a file the config names that cannot be read): no entry
        return workflow_plan.build(config, base, argv, config_args)
    try:
        with open(path, "rb") as fh:
            plan, graph = pickle.load(fh)
        provenance.know_imports(graph)
        return plan
    except Exception:  # no entry, or one that does not read whole: build it
        pass
    plan = workflow_plan.build(config, base, argv, config_args)
    try:
        _write(path, (plan, _import_graph(base)))
    except OSError:  # a read-only working directory: no entry, the plan as built
        pass
    return plan
