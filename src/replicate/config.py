"""Configuration: the one place a config is read and validated.

The workflow calls :func:`load` once at parse time (``workflow/rules/common.smk``), so a bad config
fails before any job starts, with a message naming the key, the value and what is allowed:
finiteness, the JSON schema (``workflow/schemas/config.schema.yaml``, defaults filled in), semantic
checks (chambers, experiments, the runs figures name by role, intervals, protocol overlays), and
each feature's own checks of its section (``config_errors`` of replicate.figures, .sensitivity and
.readings).  The
runs the config implies are planned and validated by :mod:`replicate.plan`.  Everything a job needs
reaches it through Snakemake ``params:`` built from what these return.
"""
from __future__ import annotations

import copy
import functools
import math
from pathlib import Path

import yaml
from jsonschema import Draft7Validator, validators

from . import choices

# re-exported: the ground floor
from .base import (  # noqa: F401
    ROOT,
    ConfigError,
    config_arg_errors,
    merge,
    multiple,
    read_yaml,
    safe_name_error,
    size_error,
    without_removed,
)

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
#: most bins of a histogram the analysis draws: memory, not resolution, bounds them; P(psi_c)'s bin is
#: also an axis of the 2-D psi_b maps (so a square of it), P(tau)'s a 1-D histogram (80 MB at 1e7)
MAX_BINS = {"psi": 100_000, "tau": 10_000_000}


def _with_defaults(cls):
    validate_props = cls.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for k, sub in properties.items():
                if "default" in sub and k not in instance:
                    instance[k] = copy.deepcopy(sub["default"])
        yield from validate_props(validator, properties, instance, schema)

    return validators.extend(cls, {"properties": set_defaults})


def _is_integer(checker, instance) -> bool:
    """JSON Schema draft 7 counts 2.0 as an integer; here an integer is an int (not a bool), so a
    whole-number float where a count is asked for is refused, not passed on to fail in a job."""
    return isinstance(instance, int) and not isinstance(instance, bool)


_Validator = validators.extend(_with_defaults(Draft7Validator),
                               type_checker=Draft7Validator.TYPE_CHECKER.redefine("integer", _is_integer))


def _allowed(err) -> str:
    v, val = err.validator, err.validator_value
    if v == "enum":
        return "one of " + ", ".join(repr(x) for x in val)
    if v == "type":
        hint = ""
        if isinstance(err.instance, str) and "number" in (val if isinstance(val, list) else [val]):
            try:
                float(err.instance)
                hint = f" (YAML 1.1 reads {err.instance} as text: write it with a decimal point, e.g. 1.0e9)"
            except ValueError:
                pass
        return f"a value of type {val}{hint}"
    if v == "minimum":
        return f"a number >= {val}"
    if v == "exclusiveMinimum":
        return f"a number > {val}"
    if v == "maximum":
        return f"a number <= {val}"
    if v == "exclusiveMaximum":
        return f"a number < {val}"
    if v == "uniqueItems":
        return "a list without repeated values (each value is one run or one curve)"
    if v in ("minItems", "maxItems"):
        return f"a list with {'at least' if v == 'minItems' else 'at most'} {val} items"
    if v == "required":
        return f"the keys {val}"
    if v == "minProperties":
        return f"at least {val} entries"
    if v == "oneOf":
        return "a positive number or a list of positive numbers"
    return f"{v} {val!r}"


def _leaf_check(key: str):
    """A check of one value of config key ``key`` (dotted) against its schema: value -> why it is
    refused, or None; None if the schema has no such key."""
    doc = _schema()
    node = doc
    for part in key.split("."):
        props = node.get("properties", {})
        if part not in props:
            return None
        node = props[part]
    v = Draft7Validator(dict(node, definitions=doc.get("definitions", {})))

    def check(value):
        errs = sorted(v.iter_errors(value), key=lambda e: list(map(str, e.absolute_path)))
        return "; ".join(_allowed(e) for e in errs) or None

    return check


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def schema() -> dict:
    """The config's JSON schema: workflow/schemas/config.schema.yaml, plus the ``targets.<name>``
    entry of every figure module that carries its own (``CONFIG_SCHEMA``, replicate.figures).
    A new copy each call (the validator fills defaults in from it); the file is parsed once."""
    return copy.deepcopy(_schema())


@functools.lru_cache(maxsize=1)
def _schema() -> dict:
    from . import figures

    doc = yaml.load(SCHEMA.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    targets = doc["properties"]["targets"]["properties"]
    for name, fig in figures.REGISTRY.items():
        if fig.CONFIG_SCHEMA is not None and name not in targets:
            targets[name] = dict(fig.CONFIG_SCHEMA, default=fig.CONFIG_SCHEMA.get("default", {}))
    return doc


def _schema_errors(cfg: dict) -> list[str]:
    msgs = []
    for err in sorted(_Validator(schema()).iter_errors(cfg), key=lambda e: list(map(str, e.absolute_path))):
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


def load(config: dict, scenarios: bool = True) -> dict:
    """Validate ``config`` (as Snakemake merged it) and return a new dict with defaults filled in.
    ``scenarios=False`` skips the check of the declared scenarios' overlays (a scenario's own config,
    whose overlays the default's check has seen).

    Raises ConfigError listing every problem found.
    """
    big = size_error(config)  # before anything walks it (issue 39, item 10)
    if big:
        raise ConfigError(f"invalid configuration:\n  {big}")
    cfg = copy.deepcopy(dict(config))
    given = _pop_derived(cfg)
    msgs = _nonfinite(cfg) or _schema_errors(cfg)
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(dict.fromkeys(msgs)))
    msgs = choices.errors(cfg, _leaf_check)
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(dict.fromkeys(msgs)))
    # the readings search's space, derived from choices: (readings.simulation / readings.analysis)
    cfg["readings"].update(choices.readings_space(cfg))
    for k, v in given.items():  # a config loaded before (its derived space) is loaded again as it was
        if v != cfg["readings"][k]:
            raise ConfigError(
                f"invalid configuration:\n  config key readings.{k}: got {v!r}, allowed: nothing (the readings "
                "search's "
                f"space is derived from choices: set choices.<name>.search instead)"
            )
    msgs = _semantic_errors(cfg) + (_scenario_errors(cfg) if scenarios else [])
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(dict.fromkeys(msgs)))
    return cfg


def _pop_derived(cfg: dict) -> dict:
    """Remove (and return) what :func:`load` derives: readings.simulation and readings.analysis."""
    r = cfg.get("readings")
    if not isinstance(r, dict):
        return {}
    return {k: r.pop(k) for k in ("simulation", "analysis") if k in r}


def _nonfinite(tree, path=()) -> list[str]:
    """Every NaN or infinity in the config (each bound check of the schema is false for NaN)."""
    if isinstance(tree, dict):
        return [m for k, v in tree.items() for m in _nonfinite(v, path + (k,))]
    if isinstance(tree, list):
        return [m for i, v in enumerate(tree) for m in _nonfinite(v, path + (i,))]
    if isinstance(tree, float) and not math.isfinite(tree):
        return [f"config key {_key(path)}: got {tree!r}, allowed: a finite number"]
    return []


#: what a declared scenario's file may set: the reading (model, analysis) and, where a reading
#: needs finer frames than a figure records, that figure's target settings (its record interval)
SCENARIO_SECTIONS = ("model", "analysis", "targets", "experiments")


def _scenario_errors(cfg: dict) -> list[str]:
    """A declared scenario (``scenarios:``, replicate.scenarios) is a safe folder name and a YAML file
    inside this repository (a relative path, no ``..``: the recorded git commit pins it) setting
    only the :data:`SCENARIO_SECTIONS`; the config with it merged in must pass the same checks (an
    unknown key, say, would otherwise be dropped silently)."""
    msgs = []
    for name, path in cfg["scenarios"].items():
        key = f"scenarios.{name}"
        why = safe_name_error(name, "scenarios")
        if why:
            msgs.append(why)
            continue
        rel = Path(path)
        if rel.is_absolute() or ".." in rel.parts or not (ROOT / rel).resolve().is_relative_to(ROOT):
            msgs.append(
                f"config key {key}: got {path!r}, allowed: a relative path inside the repository {ROOT} (no '..')"
            )
            continue
        f = ROOT / rel
        if not f.is_file():
            msgs.append(f"config key {key}: got {path!r}, allowed: a YAML file under {ROOT} (no such file)")
            continue
        try:
            over = read_yaml(f) or {}
        except ConfigError as e:
            msgs.append(f"config key {key}: got {path!r}, allowed: a YAML file ({e})")
            continue
        if not isinstance(over, dict) or set(over) - set(SCENARIO_SECTIONS):
            msgs.append(
                f"config key {key}: {path} may set only the sections {', '.join(map(repr, SCENARIO_SECTIONS))}, got "
                f"{sorted(over) if isinstance(over, dict) else type(over).__name__}"
            )
            continue
        msgs += [f"{m} (in scenario {name!r}, {path})" for m in overlay_errors(cfg, over)]
    for i, n in enumerate(cfg["sensitivity"].get("scenarios") or []):
        if n not in cfg["scenarios"]:
            msgs.append(f"config key sensitivity.scenarios.{i}: got {n!r}, allowed: one of the declared scenarios "
                        f"{sorted(cfg['scenarios'])}")
    return msgs


def overlay_errors(cfg: dict, over: dict) -> list[str]:
    """What is wrong with the overlay ``over`` itself on the validated ``cfg``: its keys and values
    checked by the schema, and the model's own consistency (length bounds around l_r).  How its
    values fit the rest of the config (a sampling interval against an experiment's frames, its runs'
    tiling: plan._plan_errors) is not its fault: a scenario that does not fit is left out of the
    run as unbuildable and named when asked for (replicate.scenarios.resolve), so a declared
    scenario never blocks results/ because of a user's own experiment."""
    merged = merge({k: v for k, v in cfg.items() if k != "scenarios"}, over)
    merged["scenarios"] = {}
    _pop_derived(merged)
    sub = _nonfinite(over) or _schema_errors(merged)
    if not sub:
        merged["readings"].update(choices.readings_space(merged))
    return sub or [m for m in _semantic_errors(merged) if m.startswith("config key model.")]


def _semantic_errors(cfg: dict) -> list[str]:
    from . import geometry
    from .plan import RUN_NAME_MAX

    msgs = []
    m = cfg["model"]
    dt = m["dt_s"]
    L = m["length"]
    if not L["l_min_mm"] <= m["l_r_mm"] <= L["l_max_mm"]:
        msgs.append(
            f"config key model.length: got l_min_mm={L['l_min_mm']}, l_max_mm={L['l_max_mm']} with "
            f"l_r_mm={m['l_r_mm']}, "
            "allowed: l_min_mm <= l_r_mm <= l_max_mm"
        )
    for section in ("chambers", "experiments"):  # names become file names: safe ones only (issue 27)
        for name in cfg[section]:
            why = safe_name_error(name, f"{section}.{name}", RUN_NAME_MAX)
            if why:
                msgs.append(why)
    if msgs:
        return msgs
    for name, spec in cfg["chambers"].items():
        key = f"chambers.{name}"
        if spec["shape"] == "polygon" and "vertices" not in spec:
            msgs.append(
                f"config key {key}.vertices: missing, allowed: a list of [x, y] vertices (mm) for shape 'polygon'"
            )
            continue
        if spec["shape"] != "polygon" and "size_mm" not in spec:
            msgs.append(
                f"config key {key}.size_mm: missing, allowed: a positive length (mm) for shape {spec['shape']!r}"
            )
            continue
        try:
            geometry.from_spec(spec)
        except ValueError as e:
            msgs.append(f"config key {key}: {e}")
    for tgt, t_cfg in cfg["targets"].items():  # the runs a figure names by role must exist
        for role, exp in t_cfg.get("roles", {}).items():
            if exp not in cfg["experiments"]:
                msgs.append(
                    f"config key targets.{tgt}.roles.{role}: got {exp!r}, allowed: one of the experiments "
                    f"{sorted(cfg['experiments'])}"
                )
        if "chamber" in t_cfg and t_cfg["chamber"] not in cfg["chambers"]:
            msgs.append(
                f"config key targets.{tgt}.chamber: got {t_cfg['chamber']!r}, allowed: one of the chambers "
                f"{sorted(cfg['chambers'])}"
            )
    a = cfg["analysis"]
    for name, e in cfg["experiments"].items():
        key = f"experiments.{name}"
        if e["chamber"] not in cfg["chambers"]:
            msgs.append(
                f"config key {key}.chamber: got {e['chamber']!r}, allowed: one of the chambers "
                f"{sorted(cfg['chambers'])}"
            )
        for k in ("record_interval_s", "shard_duration_s"):
            if not multiple(e[k], dt):
                msgs.append(f"config key {key}.{k}: got {e[k]!r}, allowed: a whole multiple of model.dt_s={dt}")
        if not multiple(a["sample_interval_s"], e["record_interval_s"]):
            msgs.append(
                f"config key analysis.sample_interval_s: got {a['sample_interval_s']!r}, allowed: a whole multiple of "
                f"experiments.{name}.record_interval_s={e['record_interval_s']}"
            )
        if a["burn_in_s"] >= e["shard_duration_s"]:
            msgs.append(
                f"config key {key}.shard_duration_s: got {e['shard_duration_s']!r}, allowed: longer than "
                f"analysis.burn_in_s={a['burn_in_s']}"
            )
    # histogram bins (P(psi_c) over [-pi/2, pi], the psi_b maps; P(tau) up to the longest run): a
    # bin of 1e-9 asked for 14 and 261 GiB inside a job (issue 27, item 5)
    longest = max([e["shard_duration_s"] for e in cfg["experiments"].values()] + [1.0])
    for key, span, most, what in (
        ("psi_bin_rad", 1.5 * math.pi, MAX_BINS["psi"], "rad of P(psi_c) (also an axis of the 2-D psi_b maps)"),
        ("tau_bin_s", longest, MAX_BINS["tau"], "s of P(tau), up to the longest named experiment"),
    ):
        if span / a[key] > most:
            msgs.append(
                f"config key analysis.{key}: got {a[key]!r}, allowed: at least {span / most:.3g} (at most {most:,} "
                "bins over "
                f"the {span:.4g} {what})"
            )
    msgs += _corner_radius_errors(cfg)
    from . import figures, readings, sensitivity

    # each feature checks its own section (what its schema cannot say)
    return msgs + figures.config_errors(cfg) + sensitivity.config_errors(cfg) + readings.config_errors(cfg)


def _corner_radius_errors(cfg: dict) -> list[str]:
    """The corner region's radius d_c against the chambers it is used in (issue 39, item 5): values that
    validate by type and range but mean nothing there.  In a polygon, d_c must be below half the
    shortest wall: else two corners' regions meet on that wall, and the corner region can cover the
    chamber (d_c 50 mm in the 40 mm square gave a calibrated-looking Pe).  Checked for the analysis's
    d_c and for every d_c the sensitivity study (choices.d_c_mm.values) and the readings search
    (choices.d_c_mm.search) use, in every chamber a named experiment or target uses."""
    import numpy as np

    from . import geometry

    used = {e["chamber"] for e in cfg["experiments"].values()} | {
        t["chamber"] for t in cfg["targets"].values() if "chamber" in t}
    walls = {}
    for name in sorted(used & set(cfg["chambers"])):
        try:
            ch = geometry.from_spec(cfg["chambers"][name])
        except ValueError:
            continue  # refused above
        v = np.asarray(ch.vertices, float)
        if len(v) >= 3:
            walls[name] = float(np.min(np.linalg.norm(np.roll(v, -1, axis=0) - v, axis=1)))
    if not walls:
        return []
    shortest, where = min((w, n) for n, w in walls.items())
    values = [("analysis.d_c_mm", cfg["analysis"]["d_c_mm"])]
    dc = cfg.get("choices", {}).get("d_c_mm", {})
    values += [("choices.d_c_mm.values", x) for x in (dc.get("values") or [])]
    values += [("choices.d_c_mm.search", x) for x in (dc.get("search") or [])]
    return [
        f"config key {key}: got {x!r}, allowed: below {shortest / 2:g} mm, half the shortest wall "
        f"({shortest:g} mm, chambers.{where}): a larger corner region meets its neighbour's on that wall"
        for key, x in values
        if isinstance(x, (int, float)) and not x < shortest / 2
    ]


def resolve_all(config: dict, base: dict) -> dict:
    """Every parse-time check of the workflow, in one place: what ``workflow/rules/common.smk`` runs
    before any rule is defined, and what ``python -m replicate.config`` runs (so the two agree).

    ``config`` is Snakemake's merged config (``config.yaml`` + ``--configfile`` + ``--config``),
    ``base`` the raw ``config.yaml``.  Resolves the scenarios (replicate.scenarios.resolve:
    results/'s config validated first, then every declared one) and plans every root's runs
    (replicate.plan).  A declared scenario whose config or runs cannot be built is left out and
    named in ``unbuildable``; the active root's failing is a ConfigError.

    Returns resolve()'s dict plus ``plans`` (root -> plan) and ``cfgs`` (root -> validated config,
    the roots planned)."""
    from . import plan as plan_
    from . import scenarios

    big = size_error(config)  # before anything walks it (issue 39, item 10)
    if big:
        raise ConfigError(f"invalid configuration:\n  {big}")
    # an override removes an experiment, chamber, scenario or choice by setting it to null (base.REMOVABLE)
    scen = scenarios.resolve(without_removed(config), base, lambda raw, active: load(raw, scenarios=active))
    cfgs, plans = {}, {}
    # results/ last: a declared scenario whose runs cannot be built is left out of its sensitivity study too
    order = sorted(scen["configs"], key=lambda r: r == scenarios.DEFAULT_ROOT)
    for root in order:
        cfg = scen["configs"][root]
        try:
            plans[root] = plan_.plan(cfg, sensitivity=root == scenarios.DEFAULT_ROOT,
                                     skip_scenarios=tuple(scen["unbuildable"]))
            cfgs[root] = cfg
        except ConfigError as err:
            name = scen["names"][root]
            if name is None or root == scen["active"]:
                raise ConfigError(f"scenario {name!r}: {err}" if name else str(err)) from None
            scen["unbuildable"][name] = str(err)
    keep = [r for r in scen["configs"] if r in plans]  # the roots in resolve()'s order (results/ first)
    return dict(scen, plans={r: plans[r] for r in keep}, cfgs={r: cfgs[r] for r in keep})


def main(argv: list[str] | None = None) -> int:
    """``python -m replicate.config [OVERRIDE.yaml ...] [--config scenario=NAME]``: check config.yaml
    merged with the overrides (in order, as ``--configfile`` merges them) exactly as the workflow
    will (:func:`resolve_all`), without running anything.

    Snakemake's own loader reports a YAML syntax error in a ``--configfile`` without the file or the
    line ("Config file is not valid JSON or YAML"); this names both.
    """
    import sys

    args = list(sys.argv[1:] if argv is None else argv)
    if any(a in ("-h", "--help") for a in args):
        print(main.__doc__.split("\n\n")[0].replace("``", ""))
        return 0
    given = {}  # --config KEY=VALUE pairs, as Snakemake reads them (scenario=NAME, compare_scenarios=[...])
    while "--config" in args:
        k = args.index("--config")
        for pair in args[k + 1:]:
            if pair.startswith("--") or "=" not in pair:
                break
            key, value = pair.split("=", 1)
            given[key] = value
        args = args[:k] + [a for a in args[k + 1:] if a.startswith("--") or "=" not in a]
    files = [ROOT / "config.yaml"] + [Path(a) for a in args]
    from snakemake.cli import parse_config  # --config values read exactly as Snakemake reads them

    raw = [f"{k}={v}" for k, v in given.items()]
    given = parse_config(raw)
    bad = config_arg_errors(raw)
    if bad:
        print("\n".join(bad), file=sys.stderr)
        return 1
    try:
        cfg: dict = {}
        for f in files:
            over = read_yaml(f)
            if not isinstance(over, dict):
                raise ConfigError(f"{f}: allowed: a mapping of config keys at the top level, got {type(over).__name__}")
            cfg = merge(cfg, over)
        r = resolve_all(dict(cfg, **given), read_yaml(ROOT / "config.yaml"))
    except (ConfigError, OSError) as e:
        print(e, file=sys.stderr)
        return 1
    p = r["plans"][r["active"]]
    left = "".join(
        f"\n  scenario {n!r} cannot be built (left out of the run): {why.splitlines()[-1].strip()}"
        for n, why in r["unbuildable"].items()
    )
    print(
        f"valid: {', '.join(map(str, files))} -> {r['active']}: {len(p['experiments'])} runs for {len(p['targets'])} "
        f"targets{left}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
