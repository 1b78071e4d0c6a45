"""Configuration: validation against the schema, the table of experiments, seeds, hashes.

The workflow calls :func:`load` once at parse time (``workflow/rules/common.smk``),
so a bad config fails before any job starts, with a message naming the key, the
value and what is allowed.  Everything a job needs reaches it through Snakemake
``params:`` built from the dictionaries returned here.

Experiments
-----------
``config["experiments"]`` names the base simulations.  Targets add generated ones
(the fig5 Pe sweep, the fig4e radii, the fig2d chamber sizes, the fig7 Pe values).
A generated experiment whose *physics* (chamber and model) equals that of a named
one, or of one generated earlier, reuses it instead of running again: the Pe = 13
square runs feed fig3b, fig3cd, fig5, fig7, fig8 and fig9 once.
"""
from __future__ import annotations

import copy
import hashlib
import json
import math
import subprocess
import zlib
from pathlib import Path

import numpy as np
import yaml
from jsonschema import Draft7Validator, validators

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"

#: Named experiments the figure targets are wired to.
REQUIRED_EXPERIMENTS = {
    "square_pe13": ("fig3b", "fig3cd", "fig5", "fig8", "fig9"),
    "square_pe13_dl": ("fig8", "fig9"),
    "circle_pe9.5": ("fig4e", "fig6b"),
}


class ConfigError(ValueError):
    """An invalid configuration: the message names the key, the value and what is allowed."""


def _with_defaults(cls):
    validate_props = cls.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for k, sub in properties.items():
                if "default" in sub and k not in instance:
                    instance[k] = copy.deepcopy(sub["default"])
        yield from validate_props(validator, properties, instance, schema)

    return validators.extend(cls, {"properties": set_defaults})


_Validator = _with_defaults(Draft7Validator)


def _allowed(err) -> str:
    v, val = err.validator, err.validator_value
    if v == "enum":
        return "one of " + ", ".join(repr(x) for x in val)
    if v == "type":
        return f"a value of type {val}"
    if v == "minimum":
        return f"a number >= {val}"
    if v == "exclusiveMinimum":
        return f"a number > {val}"
    if v == "maximum":
        return f"a number <= {val}"
    if v == "exclusiveMaximum":
        return f"a number < {val}"
    if v in ("minItems", "maxItems"):
        return f"a list with {'at least' if v == 'minItems' else 'at most'} {val} items"
    if v == "required":
        return f"the keys {val}"
    if v == "minProperties":
        return f"at least {val} entries"
    if v == "oneOf":
        return "a positive number or a list of positive numbers"
    return f"{v} {val!r}"


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def _schema_errors(cfg: dict) -> list[str]:
    schema = yaml.safe_load(SCHEMA.read_text())
    msgs = []
    for err in sorted(_Validator(schema).iter_errors(cfg), key=lambda e: list(map(str, e.absolute_path))):
        path = list(err.absolute_path)
        if err.validator == "additionalProperties":
            allowed = sorted(err.schema.get("properties", {}))
            extra = sorted(set(err.instance) - set(allowed))
            for k in extra:
                msgs.append(f"config key {_key(path + [k])}: unknown key, allowed keys here: {allowed}")
        elif err.validator == "required":
            msgs.append(f"config key {_key(path)}: {err.message}; allowed: a mapping with {_allowed(err)}")
        else:
            msgs.append(f"config key {_key(path)}: got {err.instance!r}, allowed: {_allowed(err)}")
    return msgs


def _multiple(x: float, of: float) -> bool:
    n = x / of
    return abs(n - round(n)) <= 1e-9 * max(1.0, n) and round(n) >= 1


def load(config: dict) -> dict:
    """Validate ``config`` (as Snakemake merged it) and return a new dict with defaults filled in.

    Raises ConfigError listing every problem found.
    """
    cfg = copy.deepcopy(dict(config))
    msgs = _schema_errors(cfg)
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))
    msgs = _semantic_errors(cfg)
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))
    return cfg


def _semantic_errors(cfg: dict) -> list[str]:
    from . import geometry

    msgs = []
    m = cfg["model"]
    dt = m["dt_s"]
    L = m["length"]
    if not L["l_min_mm"] <= m["l_r_mm"] <= L["l_max_mm"]:
        msgs.append(
            f"config key model.length: got l_min_mm={L['l_min_mm']}, l_max_mm={L['l_max_mm']} with l_r_mm={m['l_r_mm']}, "
            "allowed: l_min_mm <= l_r_mm <= l_max_mm"
        )
    for name, spec in cfg["chambers"].items():
        key = f"chambers.{name}"
        if spec["shape"] == "polygon" and "vertices" not in spec:
            msgs.append(f"config key {key}.vertices: missing, allowed: a list of [x, y] vertices (mm) for shape 'polygon'")
            continue
        if spec["shape"] != "polygon" and "size_mm" not in spec:
            msgs.append(f"config key {key}.size_mm: missing, allowed: a positive length (mm) for shape {spec['shape']!r}")
            continue
        try:
            geometry.from_spec(spec)
        except ValueError as e:
            msgs.append(f"config key {key}: {e}")
    for name, users in REQUIRED_EXPERIMENTS.items():
        if name not in cfg["experiments"]:
            msgs.append(f"config key experiments.{name}: missing, allowed: an experiment (it is required by {', '.join(users)})")
    a = cfg["analysis"]
    for name, e in cfg["experiments"].items():
        key = f"experiments.{name}"
        if e["chamber"] not in cfg["chambers"]:
            msgs.append(f"config key {key}.chamber: got {e['chamber']!r}, allowed: one of the chambers {sorted(cfg['chambers'])}")
        for k in ("record_interval_s", "shard_duration_s"):
            if not _multiple(e[k], dt):
                msgs.append(f"config key {key}.{k}: got {e[k]!r}, allowed: a whole multiple of model.dt_s={dt}")
        if not _multiple(a["sample_interval_s"], e["record_interval_s"]):
            msgs.append(
                f"config key analysis.sample_interval_s: got {a['sample_interval_s']!r}, allowed: a whole multiple of "
                f"experiments.{name}.record_interval_s={e['record_interval_s']}"
            )
        if a["burn_in_s"] >= e["shard_duration_s"]:
            msgs.append(f"config key {key}.shard_duration_s: got {e['shard_duration_s']!r}, allowed: longer than analysis.burn_in_s={a['burn_in_s']}")
    t = cfg["targets"]
    f5 = t["fig5"]
    d5 = f5["shard_duration_s"]
    if isinstance(d5, list) and len(d5) != len(f5["Pe"]):
        msgs.append(f"config key targets.fig5.shard_duration_s: got {len(d5)} values, allowed: one number or one per targets.fig5.Pe ({len(f5['Pe'])})")
    for tgt in ("fig5", "fig2d"):
        ri = t[tgt]["record_interval_s"]
        if not _multiple(a["sample_interval_s"], ri):
            msgs.append(f"config key targets.{tgt}.record_interval_s: got {ri!r}, allowed: a divisor of analysis.sample_interval_s={a['sample_interval_s']}")
    return msgs


# ---------------------------------------------------------------------- experiments
def _model_params(cfg: dict, Pe: float, v_r: float | None, fluct: bool) -> dict:
    m = cfg["model"]
    v = m["v_r_mm_s"] if v_r is None else v_r
    l_r = m["l_r_mm"]
    return {
        "v_r": float(v),
        "l_r": float(l_r),
        "D_r": float(v / (Pe * l_r)),  # Pe = v_r / (D_r l_r), Sec. simmodel
        "D_t": m["D_t_mm2_s"],
        "D_l": float(m["length"]["D_l_mm2_s"]) if fluct else 0.0,
        "l_min": float(m["length"]["l_min_mm"]),
        "l_max": float(m["length"]["l_max_mm"]),
        "dt": float(m["dt_s"]),
        "sliding": m["sliding"],
        "dt_follows_length": bool(m["dt_follows_length"]),
        "max_retries": int(m["max_retries"]),
    }


def _physics_key(spec: dict) -> str:
    return json.dumps({"chamber": spec["chamber"], "model": spec["model"]}, sort_keys=True)


def _fits(chamber_spec: dict, l_r: float) -> bool:
    """Whether a straight rod of length l_r fits in the chamber (longest vertex distance / diameter)."""
    from . import geometry

    ch = geometry.from_spec(chamber_spec)
    if ch.kind == geometry.KIND_CIRCLE:
        return l_r < 2 * ch.radius
    v = ch.vertices
    return l_r < np.max(np.hypot(*(v[:, None, :] - v[None, :, :]).transpose(2, 0, 1)))


def plan(cfg: dict) -> dict:
    """Every simulation the targets need and which target uses which.

    Returns ``{"experiments": name -> spec (chamber, model, shards, durations, Pe, seed),
    "targets": target -> list of experiment names (None where a run is impossible)}``.
    """
    out: dict[str, dict] = {}
    by_physics: dict[str, str] = {}

    def add(name, chamber_spec, Pe, v_r, fluct, n_shards, duration, record):
        spec = {
            "name": name,
            "chamber": dict(chamber_spec, name=chamber_spec.get("name", name)),
            "Pe": float(Pe),
            "model": _model_params(cfg, Pe, v_r, fluct),
            "n_shards": int(n_shards),
            "shard_duration_s": float(duration),
            "record_interval_s": float(record),
            "burn_in_s": float(cfg["analysis"]["burn_in_s"]),
            "seed": int(cfg["seed"]),
        }
        spec["chamber"].pop("name")
        key = _physics_key(spec)
        if key in by_physics:
            return by_physics[key]
        out[name] = spec
        by_physics[key] = name
        return name

    for name, e in cfg["experiments"].items():
        add(name, cfg["chambers"][e["chamber"]], e["Pe"], e.get("v_r_mm_s"), e["length_fluctuations"], e["n_shards"], e["shard_duration_s"], e["record_interval_s"])
    targets = target_experiments(cfg, add)
    return {"experiments": out, "targets": targets}


def target_experiments(cfg: dict, add) -> dict:
    """Experiments of each target, generating (or reusing) the ones the targets add."""
    t = cfg["targets"]
    sq = cfg["chambers"]["square40"] if "square40" in cfg["chambers"] else {"shape": "square", "size_mm": 40.0}
    f5 = t["fig5"]
    d5 = f5["shard_duration_s"]
    d5 = d5 if isinstance(d5, list) else [d5] * len(f5["Pe"])
    fig5 = [add(f"sweep_pe{pe:g}", sq, pe, None, False, f5["n_shards"], d, f5["record_interval_s"]) for pe, d in zip(f5["Pe"], d5)]
    f4 = t["fig4e"]
    circ = cfg["experiments"]["circle_pe9.5"]
    fig4e = [
        add(f"circle_r{R:g}", {"shape": "circle", "size_mm": R}, f4["Pe"], f4["v_r_mm_s"], False, f4["n_shards"], f4["shard_duration_s"], circ["record_interval_s"])
        for R in f4["R_mm"]
    ]
    fig7 = [add(f"traj_pe{pe:g}", sq, pe, None, False, 1, t["fig7"]["duration_s"] + cfg["analysis"]["burn_in_s"], 0.1) for pe in t["fig7"]["Pe"]]
    f2 = t["fig2d"]
    l_r = cfg["model"]["l_r_mm"]
    fig2d = []
    for ratio in f2["lr_over_l"]:
        side = l_r / ratio
        ch = {"shape": "square", "size_mm": side}
        if _fits(ch, l_r):
            fig2d.append(add(f"square{side:g}_pe{f2['Pe']:g}", ch, f2["Pe"], None, False, f2["n_shards"], f2["shard_duration_s"], f2["record_interval_s"]))
        else:
            fig2d.append(None)  # a rigid rod longer than the chamber's diagonal: not simulable
    return {
        "fig3b": ["square_pe13"],
        "fig3cd": ["square_pe13"],
        "fig4d": [],
        "fig4e": fig4e,
        "fig5": fig5,
        "fig6b": ["circle_pe9.5"],
        "fig7": fig7,
        "fig8": ["square_pe13", "square_pe13_dl"],
        "fig9": ["square_pe13", "square_pe13_dl"],
        "fig2d": fig2d,
    }


def shard_seed(spec: dict, shard: int) -> np.random.SeedSequence:
    """SeedSequence of shard ``shard`` of an experiment: stable under reordering and --cores."""
    return np.random.SeedSequence(spec["seed"], spawn_key=(zlib.crc32(spec["name"].encode()), int(shard)))


def config_hash(cfg: dict) -> str:
    """First 12 hex digits of the SHA-256 of the validated config as canonical JSON."""
    return hashlib.sha256(json.dumps(cfg, sort_keys=True, default=str).encode()).hexdigest()[:12]


def git_commit() -> str:
    """HEAD commit of the checkout, with '-dirty' when tracked files differ; 'unknown' outside git."""
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
        return (head or "unknown") + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def finite(x) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x)
