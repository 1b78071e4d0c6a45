"""Provenance of every output: which code ran (commit, dirty tree, package path), on which
parameters (one digest) and with which random streams (seeds) and kernel counters."""
from __future__ import annotations

import hashlib
import json
import subprocess
from functools import lru_cache
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
ROOT = PACKAGE.parents[1]


def digest(obj) -> str:
    """First 12 hex digits of the SHA-256 of ``obj`` as canonical JSON (sorted keys; anything JSON
    cannot write is written as its str)."""
    return hashlib.sha256(json.dumps(obj, sort_keys=True, default=str).encode()).hexdigest()[:12]


def git_commit() -> str:
    """HEAD commit of the checkout, with '-dirty' when tracked files differ; 'unknown' outside git."""
    try:
        head = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, timeout=10
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=ROOT,
            capture_output=True,
            text=True,
            timeout=10,
        ).stdout.strip()
        return (head or "unknown") + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def seeds_of(analyses: dict) -> list:
    """The random stream of every shard behind ``analyses`` (name -> analysis)."""
    out = []
    for name, a in analyses.items():
        for m in json.loads(str(a["shard_meta"])):
            out.append(
                {
                    "experiment": name,
                    "shard": m["shard"],
                    "entropy": m["seed_entropy"],
                    "spawn_key": m["seed_spawn_key"],
                }
            )
    return out


def counters_of(analyses: dict) -> dict:
    """The kernel's counters (wall hits, redraws, ...) summed over the shards of each run."""
    out = {}
    for name, a in analyses.items():
        tot = {}
        for m in json.loads(str(a["shard_meta"])):
            for k, v in m["counters"].items():
                tot[k] = tot.get(k, 0) + v
        out[name] = tot
    return out


#: file -> the modules it imports, known without parsing it (replicate.plan_cache: read from an entry whose
#: key holds the bytes of every such file)
_KNOWN: dict = {}


def know_imports(graph: dict) -> None:
    """Take ``graph`` (file path -> the package's modules it imports) as known: :func:`sources` then
    parses none of those files.  Only for a graph made from the files as they are now."""
    _KNOWN.update({k: frozenset(v) for k, v in graph.items()})


def imports_of(path: Path) -> list[str]:
    """The package's modules the file ``path`` imports (sorted dotted names)."""
    return sorted(_imports(Path(path).resolve()))


@lru_cache(maxsize=None)
def _imports(path: Path) -> frozenset[str]:
    """Modules of this package that the file ``path`` imports (dotted names under 'replicate')."""
    import ast

    known = _KNOWN.get(str(path.resolve()))
    if known is not None:
        return known
    tree = ast.parse(path.read_text())
    inside = path.resolve().is_relative_to(PACKAGE)
    pkg = list(path.resolve().relative_to(PACKAGE.parent).parts[:-1]) if inside else []  # e.g. [replicate, figures]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level and inside:
                base = pkg[: len(pkg) - node.level + 1]
                mod = base + (node.module.split(".") if node.module else [])
            elif node.module and node.module.split(".")[0] == "replicate":
                mod = node.module.split(".")
            else:
                continue
            out.add(".".join(mod))
            out.update(".".join(mod + [a.name]) for a in node.names)  # `from . import x` names modules
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.split(".")[0] == "replicate")
    return frozenset(out)


def module_file(module: str) -> Path | None:
    """The source file of the package's module ``module`` (a dotted name under 'replicate'; a package's
    __init__.py), None where there is none."""
    return _file_of(module)


@lru_cache(maxsize=None)
def _file_of(module: str) -> Path | None:
    parts = module.split(".")[1:]
    f = PACKAGE.joinpath(*parts)
    if f.with_suffix(".py").is_file():
        return f.with_suffix(".py")
    if (f / "__init__.py").is_file():
        return f / "__init__.py"
    return None


def sources(*files) -> list[str]:
    """Every source file of this package that ``files`` (scripts or modules) import, transitively.

    A rule lists these as inputs, so a change to any module its script uses reruns it, and only
    those (``replicate.workflow_plan.WorkflowPlan.sources``).
    """
    return sorted({str(p) for f in files for p in _closure(Path(f).resolve())})


@lru_cache(maxsize=None)
def _closure(start: Path) -> frozenset[Path]:
    """The package's files that ``start`` imports, transitively (each module's package too)."""
    seen: set[Path] = set()
    todo = [start]
    while todo:
        f = todo.pop()
        for m in _imports(f):
            g = _file_of(m)
            if g is not None and g not in seen:
                seen.add(g)
                todo.append(g)
            parent = _file_of(".".join(m.split(".")[:-1])) if m.count(".") > 1 else None
            if parent is not None and parent not in seen:  # a module's package __init__ runs first
                seen.add(parent)
                todo.append(parent)
    return frozenset(seen)
