"""Configuration, the ground floor of its check: the schema machinery and the checks of the core sections.

Read and validate a config with :func:`replicate.checker.load` (the whole check, what the workflow runs
once at parse time in ``replicate.workflow_plan.build``).  This module holds what that check is built from
and imports nothing above the ground floor (base, choices, geometry): the JSON schema's validator with
defaults filled in (``workflow/schemas/config.schema.yaml``; each figure's ``targets.<name>`` entry is
its own module's, added by the checker), finiteness, the size bound, the readings search's derived
space (:func:`validated`) and the semantic checks of the core sections (model, chambers, experiments,
analysis, the runs figures name by role: :func:`core_errors`).  Each feature's own checks of its
section live with the feature (``config_errors`` of replicate.figures, .sensitivity, .coarse_step; the readings search's
``choices.readings_errors``).
"""
from __future__ import annotations

import copy
import functools
import math
import re

import numpy as np
import yaml
from jsonschema import Draft7Validator, validators

from . import choices, geometry, shapes

# re-exported: the ground floor
from .base import (  # noqa: F401
    ROOT,
    RUN_NAME_MAX,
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


def _shown(value) -> str:
    """A refused value as a message shows it: a long list or mapping by its length and ends, not whole."""
    if isinstance(value, (list, dict)) and len(value) > 8:
        items = list(value)
        return f"{type(value).__name__} of {len(value)} items ({items[0]!r}, {items[1]!r}, ..., {items[-1]!r})"
    return repr(value)


def typed_config_values(pairs: list[str] | tuple = ()) -> dict:
    """The nested values of a command line's ``--config KEY=VALUE`` pairs, typed as a --configfile types them
    (issue 52, item 1).  Snakemake reads a value that is not a number or a bool with YAML's base loader, so
    every number inside a mapping or a list arrives as text (``analysis={d_c_mm: 2.5}`` gives ``'2.5'``); here
    such a value is read with YAML's safe loader, as a --configfile is, so ``--config 'analysis={d_c_mm: 2.5}'``
    sets the one key, a number, and Snakemake's deep merge keeps the rest of the section.  A dotted key
    (``analysis.d_c_mm=2.5``) is the nested key it names; Snakemake's own parser refuses it before the workflow
    runs, so only ``python -m replicate.checker`` meets one.  Top-level scalars keep Snakemake's reading (not
    returned)."""
    out: dict = {}
    for pair in pairs:
        key, sep, raw = str(pair).partition("=")
        if not sep or not raw:
            continue
        try:
            value = yaml.safe_load(raw)
        except yaml.YAMLError:
            continue  # Snakemake's own reading stands (text)
        parts = key.split(".")
        if len(parts) == 1 and not isinstance(value, (dict, list)):
            continue
        for part in reversed(parts[1:]):
            value = {part: value}
        out = merge(out, {parts[0]: value})
    return out


def _number_hint(text: str) -> str:
    """Why a number arrived as text, and how to write it (issue 52: '2.5' got the exponent's hint)."""
    m = re.fullmatch(r"\s*([+-]?)(\d+)(?:\.(\d*))?[eE]([+-]?)(\d+)\s*", text)
    if m:  # YAML 1.1 reads a float with an exponent only with a decimal point and a signed exponent
        fixed = f"{m[1]}{m[2]}.{m[3] or '0'}e{m[4] or '+'}{m[5]}"
        return f" (YAML 1.1 reads {text} as text: write {fixed}, with a decimal point and a signed exponent)"
    return (f" ({text!r} arrived as text: quoted, or inside a --config value such as 'analysis={{...}}'; "
            "write it unquoted in a --configfile)")


def _allowed(err) -> str:
    v, val = err.validator, err.validator_value
    if v == "enum":
        return "one of " + ", ".join(repr(x) for x in val)
    if v == "type":
        hint = ""
        if isinstance(err.instance, str) and "number" in (val if isinstance(val, list) else [val]):
            try:
                float(err.instance)
                hint = _number_hint(err.instance)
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
        consts = [o["const"] for o in val if isinstance(o, dict) and "const" in o]
        return "a positive number or a list of positive numbers" + "".join(f", or {c!r}" for c in consts)
    return f"{v} {val!r}"


def _leaf_check(key: str, doc: dict):
    """A check of one value of config key ``key`` (dotted) against its entry in the schema ``doc``:
    value -> why it is refused, or None; None if the schema has no such key."""
    node = doc
    for part in key.split("."):
        props = node.get("properties", {})
        if part not in props:
            return None
        node = props[part]
    # a value set by a choice or an override may set some keys of a section: the section's required keys
    # (those config.yaml states, issue 50) are the merged configuration's to have, not this value's
    node = {k: v for k, v in node.items() if k != "required"}
    v = Draft7Validator(dict(node, definitions=doc.get("definitions", {})))

    def check(value):
        errs = sorted(v.iter_errors(value), key=lambda e: list(map(str, e.absolute_path)))
        return "; ".join(_allowed(e) for e in errs) or None

    return check


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


@functools.lru_cache(maxsize=1)
def _base_schema() -> dict:
    doc = yaml.load(SCHEMA.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    # a chamber's shape: one of the shape modules' config shapes (replicate.shapes.SPECS), so that a new
    # shape is declared in its own module only
    doc["properties"]["chambers"]["additionalProperties"]["properties"]["shape"] = {"enum": list(shapes.SPECS)}
    return doc


def base_schema() -> dict:
    """workflow/schemas/config.schema.yaml, without the figures' own ``targets.<name>`` entries
    (:func:`replicate.checker.schema` adds them).  A new copy each call (the validator fills defaults
    in from it); the file is parsed once."""
    return copy.deepcopy(_base_schema())


def schema_errors(cfg: dict, doc: dict) -> list[str]:
    """Every way ``cfg`` breaks the JSON schema ``doc`` (defaults are filled into ``cfg`` on the way),
    each naming the key, the value and what is allowed."""
    msgs = []
    for err in sorted(_Validator(copy.deepcopy(doc)).iter_errors(cfg), key=lambda e: list(map(str, e.absolute_path))):
        path = list(err.absolute_path)
        if err.validator == "additionalProperties":
            allowed = sorted(err.schema.get("properties", {}))
            extra = sorted(set(err.instance) - set(allowed))
            for k in extra:
                msgs.append(f"config key {_key(path + [k])}: unknown key, allowed keys here: {allowed}")
        elif err.validator == "required":
            msgs.append(f"config key {_key(path)}: {err.message}; allowed: a mapping with {_allowed(err)}")
        else:
            msgs.append(f"config key {_key(path)}: got {_shown(err.instance)}, allowed: {_allowed(err)}")
    return msgs


def validated(config: dict, doc: dict) -> dict:
    """``config`` (as Snakemake merged it) checked against the schema ``doc`` (size, finiteness, the
    schema with defaults filled in, the declared choices) and returned as a new dict with defaults
    filled in and the readings search's space derived (readings.simulation / readings.analysis from
    ``choices:``).  Raises ConfigError listing every problem found.  The semantic checks come after
    (:func:`core_errors` and each feature's, in :func:`replicate.checker.load`)."""
    big = size_error(config)  # before anything walks it: a config of millions of entries
    if big:
        raise ConfigError(f"invalid configuration:\n  {big}")
    cfg = copy.deepcopy(dict(config))
    given = pop_derived(cfg)
    msgs = nonfinite(cfg) or schema_errors(cfg, doc)
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(dict.fromkeys(msgs)))
    msgs = choices.errors(cfg, lambda key: _leaf_check(key, doc))
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(dict.fromkeys(msgs)))
    cfg["readings"].update(choices.readings_space(cfg))
    for k, v in given.items():  # a config loaded before (its derived space) is loaded again as it was
        if v != cfg["readings"][k]:
            raise ConfigError(
                f"invalid configuration:\n  config key readings.{k}: got {v!r}, allowed: nothing "
                "(the readings search's space is derived from choices: set choices.<name>.search instead)"
            )
    return cfg


def pop_derived(cfg: dict) -> dict:
    """Remove (and return) what :func:`validated` derives: readings.simulation and readings.analysis."""
    r = cfg.get("readings")
    if not isinstance(r, dict):
        return {}
    return {k: r.pop(k) for k in ("simulation", "analysis") if k in r}


def nonfinite(tree, path=()) -> list[str]:
    """Every NaN or infinity in the config (each bound check of the schema is false for NaN)."""
    if isinstance(tree, dict):
        return [m for k, v in tree.items() for m in nonfinite(v, path + (k,))]
    if isinstance(tree, list):
        return [m for i, v in enumerate(tree) for m in nonfinite(v, path + (i,))]
    if isinstance(tree, float) and not math.isfinite(tree):
        return [f"config key {_key(path)}: got {tree!r}, allowed: a finite number"]
    return []


def name_errors(cfg: dict) -> list[str]:
    """The first semantic checks of the schema-valid ``cfg``, before any other: the length bounds
    around l_r and safe chamber and run names (names become file names)."""
    msgs = []
    m = cfg["model"]
    L = m["length"]
    if not L["l_min_mm"] <= m["l_r_mm"] <= L["l_max_mm"]:
        msgs.append(
            f"config key model.length: got l_min_mm={L['l_min_mm']}, "
            f"l_max_mm={L['l_max_mm']} with l_r_mm={m['l_r_mm']}, allowed: l_min_mm <= l_r_mm <= l_max_mm"
        )
    for section in ("chambers", "experiments"):  # names become file names: safe ones only
        for name in cfg[section]:
            why = safe_name_error(name, f"{section}.{name}", RUN_NAME_MAX)
            if why:
                msgs.append(why)
    return msgs


def core_errors(cfg: dict) -> list[str]:
    """The semantic checks of the core sections of ``cfg`` (schema-valid, its names checked by
    :func:`name_errors`): each chamber's shape, the runs and chambers figures name, every
    experiment's intervals against dt and the sampling interval, the histograms' bin counts, the
    corner region's radius against the chambers."""
    msgs = []
    dt = cfg["model"]["dt_s"]
    for name, spec in cfg["chambers"].items():
        key = f"chambers.{name}"
        need, allowed = shapes.SPEC_NEEDS[spec["shape"]]
        if need not in spec:
            msgs.append(f"config key {key}.{need}: missing, allowed: {allowed} for shape {spec['shape']!r}")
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
    # bin of 1e-9 asked for 14 and 261 GiB inside a job
    longest = max([e["shard_duration_s"] for e in cfg["experiments"].values()] + [1.0])
    for key, span, most, what in (
        ("psi_bin_rad", 1.5 * math.pi, MAX_BINS["psi"], "rad of P(psi_c) (also an axis of the 2-D psi_b maps)"),
        ("tau_bin_s", longest, MAX_BINS["tau"], "s of P(tau), up to the longest named experiment"),
    ):
        if span / a[key] > most:
            msgs.append(
                f"config key analysis.{key}: got {a[key]!r}, allowed: at least {span / most:.3g} "
                f"(at most {most:,} bins over the {span:.4g} {what})"
            )
    return msgs + _corner_radius_errors(cfg)


def _corner_radius_errors(cfg: dict) -> list[str]:
    """The corner region's radius d_c against the chambers it is used in: values that
    validate by type and range but mean nothing there.  In a polygon, d_c must be below half the
    shortest wall: else two corners' regions meet on that wall, and the corner region can cover the
    chamber (d_c 50 mm in the 40 mm square gave a calibrated-looking Pe).  Checked for the analysis's
    d_c and for every d_c the sensitivity study (choices.d_c_mm.values) and the readings search
    (choices.d_c_mm.search) use, in every chamber a named experiment or target uses."""
    used = {e["chamber"] for e in cfg["experiments"].values()} | {
        t["chamber"] for t in cfg["targets"].values() if "chamber" in t}
    walls = {}
    for name in sorted(used & set(cfg["chambers"])):
        try:
            ch = geometry.from_spec(cfg["chambers"][name])
        except (ValueError, KeyError):
            continue  # refused above (a shape without its size or vertices: "missing")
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


if __name__ == "__main__":  # the checker's old name (issue 52): forward to it, by name (config is below it)
    import runpy
    import sys

    print("replicate.config is the schema machinery; the command is python -m replicate.checker:", file=sys.stderr)
    runpy.run_module("replicate.checker", run_name="__main__", alter_sys=True)

