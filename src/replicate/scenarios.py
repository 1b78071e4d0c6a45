"""Scenarios: named readings of the paper, each built into a results folder of its own.

A *scenario* is a named set of overrides of ``config.yaml``.  Its figures, metrics, scorecard and
reports go to ``results/scenarios/<name>/``, laid out as ``results/`` is; its simulations and
analyses go to the shared caches ``results/sim/<key>/`` and ``results/analysis/<key>.npz``, keyed
by what they compute, so two scenarios that differ only in analysis choices simulate nothing new,
and two with the same analysis of the same runs analyse it once.

Where the scenarios come from (:func:`resolve`):

* ``--config scenario=NAME`` (with any ``--configfile``): the *active* scenario is ``NAME``, its
  config ``config.yaml`` + the ``--configfile`` overrides (+ the declared overlay of ``NAME``, if
  ``config.yaml`` declares one).  ``results/`` keeps the plain ``config.yaml`` reading, untouched.
* no ``scenario=``: ``results/`` is built from ``config.yaml`` + the ``--configfile`` overrides, in
  place, as Snakemake users expect; :func:`notice` names the keys that differ, and the scorecard
  and the index page say so.
* ``scenarios:`` in ``config.yaml``: named overlays (the protocols), each on top of the config that
  builds ``results/``; ``snakemake all_figures --config scenario=converged`` builds one whole.

Keys.  A simulation's key (:func:`sim_key`) is its run name (the seed's stream follows it:
``replicate.seeds``), made a safe path component, and a hash of everything the shards depend on:
chamber, Pe, model, shards, rods, duration, frame interval, start, seed.  The analysis burn-in is
not part of it (the shards do not depend on it).  An analysis's key (:func:`analysis_key`) adds a
hash of the analysis keys the observables depend on (:data:`ANALYSIS_KEYS`).  The
run's spec is written beside its shards (``spec.json``), so a key can be read back.
"""
from __future__ import annotations

import difflib
import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path

from . import runspec
from .base import ROOT, ConfigError, differences, merge, read_yaml, safe_name_error

#: The root folder of the default reading, and of scenario ``name``
DEFAULT_ROOT = "results"


def root(name: str | None) -> str:
    return DEFAULT_ROOT if name is None else f"{DEFAULT_ROOT}/scenarios/{name}"


#: The analysis keys the observables and stays depend on (the rest only enter the fits): an analysis
#: cache key's ingredients, defined here (the planner's floor, no numerics) and used by replicate.analysis
ANALYSIS_KEYS = ("d_c_mm", "sample_interval_s", "contact_rule", "stay_end_rule", "min_exit_s", "burn_in_s")


def _digest(obj, n: int) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True, default=float).encode()).hexdigest()[:n]


def _readable(name: str) -> str:
    s = re.sub(r"[^A-Za-z0-9_.-]", "_", str(name))[:48].lstrip(".")
    return s or "run"


def sim_spec(spec: dict) -> dict:
    """What a run's shards depend on: its spec without the analysis settings it carries
    (:func:`replicate.runspec.simulated`, which refuses a key no run has)."""
    return runspec.simulated(spec)


def sim_key(spec: dict) -> str:
    """``<run name>-<hash of what its shards depend on>``: the folder of its shards."""
    return f"{_readable(spec['name'])}-{_digest(sim_spec(spec), 12)}"


def analysis_key(spec: dict, analysis: dict) -> str:
    """``<sim key>-a<hash of the analysis keys>``: the file of the run's analysis under ``analysis``."""
    return f"{sim_key(spec)}-a{_digest({k: analysis[k] for k in ANALYSIS_KEYS}, 8)}"


def declared(cfg: dict) -> dict:
    """name -> overlay (a dict with ``model``/``analysis`` sections) of every scenario a *validated*
    config declares under ``scenarios:`` (replicate.checker checks the files first)."""
    return {name: read_yaml(ROOT / path) or {} for name, path in (cfg.get("scenarios") or {}).items()}


@dataclass(frozen=True, kw_only=True)
class Scenarios:
    """Every scenario of one workflow run, validated (what :func:`resolve` returns)."""

    #: the root the targets build: results/ or results/scenarios/<name>
    active: str
    #: the active scenario's name (None for results/)
    name: str | None
    #: root -> its validated config (results/ first)
    configs: dict
    #: root -> its scenario's name (None for results/)
    names: dict
    #: config keys that differ from config.yaml in place (results/ holds a non-default reading)
    overridden: list
    #: the lines the run announces (which protocol and overrides a scenario is built from)
    announced: list
    #: declared scenario -> why its config cannot build every figure (left out of the run)
    unbuildable: dict


def resolve(config: dict, base: dict, load) -> Scenarios:
    """Every scenario of this workflow run, validated (:class:`Scenarios`).

    ``config`` is Snakemake's merged config (``config.yaml`` + ``--configfile`` + ``--config``),
    ``base`` the raw ``config.yaml``; ``load(raw, active)`` validates one root's config (checking
    the declared scenarios' files where ``active``) and raises ConfigError.  results/'s config is
    validated first, so a bad scenario file is named before anything reads it.
    """
    config = dict(config)
    base_declared = dict(base.get("scenarios") or {})
    for n, path in (config.get("scenarios") or {}).items():
        # a name config.yaml declares says what it builds: an override may not point it at another protocol
        if n in base_declared and path is not None and path != base_declared[n]:
            raise ConfigError(
                f"config key scenarios.{n}: got {path!r}, allowed: config.yaml's {base_declared[n]!r} (a declared "
                f"name says what it builds; declare {path!r} under a new name, e.g. scenarios: {{my_{n}: {path}}})")
    name = config.pop("scenario", None)
    if isinstance(name, int) and not isinstance(name, bool):  # --config scenario=2024 arrives as a number
        name = str(name)
    if name is not None:
        why = safe_name_error(name, "scenario")
        if why:
            raise ConfigError(why)
    raw_default = config if name is None else base
    if "compare_scenarios" in raw_default:
        raw_default = dict(raw_default, compare_scenarios=_as_list(raw_default["compare_scenarios"]))
    if name is not None:
        config.pop("compare_scenarios", None)  # the columns are results/'s scorecard's
    try:
        default = load(raw_default, True)
    except ConfigError as err:
        if name is None:
            raise
        # under scenario=NAME, results/'s reading is config.yaml alone, validated too (a newcomer's figure entry
        # in an override file only: every plain build would be refused the same way)
        raise ConfigError(f"config.yaml alone (results/'s reading, beside which scenario {name!r} is built) is "
                          f"invalid: {err}\n  a key every build needs, such as a new figure's targets entry, goes in "
                          "config.yaml itself (docs/development.md, \"Adding a figure\")") from None
    overlays = declared(default)
    configs, names, unbuildable = {DEFAULT_ROOT: default}, {DEFAULT_ROOT: None}, {}
    for n, over in overlays.items():
        if n == name:
            continue
        try:
            configs[root(n)] = load(merge(raw_default, over), False)
            names[root(n)] = n
        except ConfigError as err:  # left out of this run; building it names why
            unbuildable[n] = str(err)
    announced = []
    if name is not None:
        configs[root(name)], announced = _active(name, config, base, overlays, load)
        names[root(name)] = name
    for i, n in enumerate(default["compare_scenarios"]):
        if n in unbuildable:
            raise ConfigError(
                f"config key compare_scenarios.{i}: got {n!r}, allowed: a scenario that can be built; {n!r} cannot: "
                f"{unbuildable[n]}"
            )
        if n not in overlays:
            raise ConfigError(
                f"config key compare_scenarios.{i}: got {n!r}, allowed: one of the scenarios {sorted(overlays)} "
                "(declared under scenarios: in config.yaml)"
            )
    overridden = [k for k in differences(base, config) if k.split(".")[0] not in _NO_READING] if name is None else []
    return Scenarios(active=root(name), name=name, configs=configs, names=names, overridden=overridden,
                     announced=announced, unbuildable=unbuildable)


def _leaf(tree: dict, key: str):
    for part in key.split("."):
        if not isinstance(tree, dict) or part not in tree:
            return KeyError
        tree = tree[part]
    return tree


def _active(name: str, config: dict, base: dict, overlays: dict, load) -> tuple[dict, list[str]]:
    """The config of the active scenario ``name`` and the line announcing what made it (docs/usage.md,
    "Scenarios": one rule).  A scenario is config.yaml, then its protocol where one is declared
    under ``scenarios:`` (in config.yaml or in a ``--configfile``), then the user's overrides
    (``--configfile``, ``--config``) of keys the protocol does not set.  Refused: an override that
    sets a key the protocol sets to another value (the name would no longer say what is built), and
    a name that is neither declared nor given any override (a typo would build the default reading
    under a new name), and a new name that differs from a declared one by a letter or two
    (difflib's ratio >= 0.8: a typo of it, most likely)."""
    declared_here = dict(config.get("scenarios") or {})
    if name in (base.get("scenarios") or {}) and declared_here.get(name) is None:
        # removed by an override (scenarios: {name: null}) and then named: refused by name (docs/usage.md)
        raise ConfigError(
            f"config key scenario: got {name!r}, allowed: a scenario your overrides do not remove "
            f"(they set scenarios.{name} to null); drop that line, or name another scenario")
    user = [k for k in differences(base, config) if k.split(".")[0] not in ("scenarios",) + _NO_READING]
    if name in declared_here and name not in overlays:  # declared in an override file: validate it there
        try:
            overlays = dict(overlays, **declared(load(config, True)))
        except ConfigError as err:
            raise ConfigError(f"scenario {name!r}: {err}") from None
    over = overlays.get(name)
    # a typo of a declared name first: "did you mean" helps more than the list of every name (issue 52)
    near = difflib.get_close_matches(name, list(overlays), n=1, cutoff=0.8) if over is None else []
    if near and not user:
        raise ConfigError(
            f"config key scenario: got {name!r}, allowed: a declared scenario; did you mean {near[0]!r}? "
            "(no override is given either, so this name would build config.yaml's reading under a new name)")
    if over is None and not user:
        kept = Path(root(name)) / OVERRIDES_FILE
        again = (f"; its build kept its overrides: --configfile {kept} --config scenario={name}"
                 if kept.is_file() else "")
        raise ConfigError(
            f"config key scenario: got {name!r}, "
            f"allowed: a declared scenario ({', '.join(sorted(overlays)) or 'none'}), "
            "or a new name given with overrides (--configfile or --config) that change the reading; "
            f"this name is neither (a typo would build config.yaml's reading under a new name){again}")
    if near:
        raise ConfigError(
            f"config key scenario: got {name!r}, "
            "allowed: a declared scenario or a new name not one letter or two from one; "
            f"did you mean {near[0]!r}? (a new name with overrides builds them, not {near[0]}'s protocol)")
    clash = [k for k in user
             if over is not None and _leaf(over, k) is not KeyError and _leaf(over, k) != _leaf(config, k)]
    if clash:
        raise ConfigError(
            f"scenario {name!r}: the overrides set {', '.join(f'{k} = {_leaf(config, k)!r}' for k in clash)}, "
            f"which its protocol {declared_here.get(name, '')} sets to "
            f"{', '.join(repr(_leaf(over, k)) for k in clash)}; "
            "allowed: an override of a key the protocol does not set (build the other value under another name)")
    try:
        cfg = load(merge(config, over or {}), True)
    except ConfigError as err:
        raise ConfigError(f"scenario {name!r}: {err}") from None
    src = f"protocol {declared_here[name]}" if over is not None else "no protocol"
    line = f"scenario {name}: config.yaml + {src}" + (f" + your overrides of {', '.join(user[:12])}" if user else "")
    return cfg, [line]


#: top-level keys that choose what is built or shown, not the reading
_NO_READING = ("compare_scenarios",)


def _as_list(v):
    """``--config compare_scenarios=a,b`` arrives as the string 'a,b'; a YAML list as a list."""
    if isinstance(v, str):
        return [x.strip() for x in v.split(",") if x.strip()]
    return list(v) if isinstance(v, (list, tuple)) else [v]


def differences_from_default(default: dict, cfg: dict) -> list[str]:
    """``key = value`` for every config leaf of scenario config ``cfg`` that differs from ``default``."""
    out = []
    for k in differences(default, cfg):
        if k.split(".")[0] in ("scenarios",) + _NO_READING:
            continue
        v = cfg
        for part in k.split("."):
            v = v.get(part) if isinstance(v, dict) else None
        out.append(f"{k} = {v!r}")
    return out


def overrides_of(default: dict, cfg: dict) -> dict:
    """The leaves of scenario config ``cfg`` that differ from ``default``, as an override file holds them
    (nested; a key the scenario removes as null): what ``--configfile`` would give to build it again."""
    out: dict = {}
    for k in differences(default, cfg):
        if k.split(".")[0] in ("scenarios",) + _NO_READING or k == "(top level)":
            continue
        v = cfg
        for part in k.split("."):
            v = v.get(part) if isinstance(v, dict) else None
        node = out
        *head, last = k.split(".")
        for part in head:
            node = node.setdefault(part, {})
        node[last] = v
    return out


#: the file in a scenario's folder that keeps what it was built from (rule scenario_overrides)
OVERRIDES_FILE = "overrides.yaml"


def notice(overridden: list[str]) -> str | None:
    """The one line printed when ``results/`` holds a reading other than ``config.yaml``'s."""
    if not overridden:
        return None
    keys = ", ".join(overridden[:12]) + (f" and {len(overridden) - 12} more" if len(overridden) > 12 else "")
    return (f"results/ now holds a non-default reading: these config keys differ from config.yaml: {keys} "
            "(to keep results/ as config.yaml's, build the overrides as a scenario: --config scenario=NAME)")
