"""What a ReScience C replication states beside its results, generated at build time:
the open choices with our default and the reason written beside it in ``config.yaml``, the
computational cost per target from Snakemake's benchmark files, the machine, and the software
versions of the running environment."""
from __future__ import annotations

import os
import platform
import re
from importlib import metadata
from pathlib import Path

from . import provenance

#: the distributions whose versions the article states (requirements.txt pins them)
PACKAGES = ("numpy", "scipy", "numba", "llvmlite", "matplotlib", "scikit-learn", "pandas", "snakemake", "papermill",
            "jupytext", "typst")
CONFIG = provenance.PACKAGE.parents[1] / "config.yaml"


def versions() -> list[dict]:
    out = [{"name": "Python", "version": platform.python_version()}]
    for p in PACKAGES:
        try:
            out.append({"name": p, "version": metadata.version(p)})
        except metadata.PackageNotFoundError:
            out.append({"name": p, "version": "not installed"})
    return out


def machine() -> dict:
    """The CPU model and core count of the machine that builds the article (the benchmarks' machine
    when the build ran there), the OS."""
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    system = f"{platform.system()} {platform.release()}"
    return {"cpu": cpu or "unknown", "cores": os.cpu_count() or 0, "system": system}


def _seconds(tsv: Path) -> float:
    lines = tsv.read_text().splitlines()
    return float(lines[1].split("\t")[0]) if len(lines) > 1 else 0.0


def cost(root) -> dict:
    """Job time (s) from ``root``/benchmarks: per stage (the folder, or the file for top-level ones)
    and per figure target (its measure and plot jobs; simulations and analyses are shared between
    targets through the caches and are counted per stage only)."""
    bench = Path(root) / "benchmarks"
    stages: dict = {}
    targets: dict = {}
    if not bench.is_dir():
        return {"stages": {}, "targets": {}, "total": 0.0}
    for f in sorted(bench.rglob("*.tsv")):
        rel = f.relative_to(bench)
        stage = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        if stage == "readings":  # the readings search: not part of all_figures (its record states its cost)
            continue
        s = _seconds(f)
        stages[stage] = stages.get(stage, 0.0) + s
        if rel.parts[0] in ("measure", "plot") and len(rel.parts) == 2:
            targets.setdefault(rel.stem, {"measure": 0.0, "plot": 0.0})[rel.parts[0]] += s
    return {"stages": stages, "targets": targets, "total": sum(stages.values())}


def _comment(key: str, text: str) -> str:
    """The comment written beside ``key`` (dotted: section.leaf) in config.yaml, with its
    continuation lines (the comment-only lines after it indented deeper than the key)."""
    section, leaf = key.split(".", 1)
    lines = text.splitlines()
    try:
        start = next(i for i, ln in enumerate(lines) if re.match(rf"^{re.escape(section)}:", ln))
    except StopIteration:
        return ""
    for i in range(start + 1, len(lines)):
        ln = lines[i]
        if ln and not ln.startswith((" ", "#")):
            break
        m = re.match(rf"^(\s+){re.escape(leaf)}:[^#]*#\s?(.*)$", ln)
        if m:
            parts = [m.group(2).strip()]
            indent = len(m.group(1))
            for nxt in lines[i + 1:]:  # comment-only lines indented below the key (not a next key's comment)
                if nxt.strip().startswith("#") and len(nxt) - len(nxt.lstrip()) > indent:
                    parts.append(nxt.strip().lstrip("#").strip())
                else:
                    break
            return " ".join(parts)
    return ""


def open_choices(cfg: dict, text: str | None = None) -> list[dict]:
    """Every declared open choice (``choices:``): what it is, what the paper says, our default (the
    resolved config's value) and why (the comment beside the key in config.yaml)."""
    text = CONFIG.read_text() if text is None else text
    out = []
    for name, c in cfg.get("choices", {}).items():
        section, leaf = c["key"].split(".", 1)
        default = cfg.get(section, {}).get(leaf)
        why = _comment(c["key"], text)
        # a choice whose alternatives also set other keys (``also``) acts only where those keys take those
        # values: under a default where they do not, the key is inactive and the rule in force is theirs
        off = {k: cfg.get(k.split(".", 1)[0], {}).get(k.split(".", 1)[1]) for k, v in (c.get("also") or {}).items()
               if cfg.get(k.split(".", 1)[0], {}).get(k.split(".", 1)[1]) != v}
        if off:
            rule = "; ".join(f"{k} = {v}" for k, v in off.items())
            default = f"{default} (not in force: {rule})"
            why = f"in force: {rule} ({'; '.join(_comment(k, text) for k in off)}); {why}"
        out.append({"name": name, "key": c["key"], "what": c.get("what", name), "paper": c.get("paper", ""),
                    "default": default, "why": why})
    return out


def in_force(choice: dict) -> str:
    """A choice's default as the rule in force, for a reader: its value, or where the default makes the key
    inactive, the rule that is in force instead (an :func:`open_choices` row)."""
    d = str(choice["default"])
    m = re.search(r"\(not in force: ([\w.]+) = ([^)]+)\)", d)
    if m:
        return f"{m.group(2)}, under which this setting is not used"
    return d
