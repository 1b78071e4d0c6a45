"""The whole check of a configuration: what the workflow runs once at parse time, and its command line.

:func:`load` validates a config (as Snakemake merged it) and returns it with defaults filled in, or
raises a ConfigError listing every problem, each naming the key, the value and what is allowed.  It
is built from three floors: replicate.config's schema machinery and core checks (:func:`replicate.config.validated`,
:func:`replicate.config.core_errors`), each feature's check of its own section (``config_errors`` of
replicate.figures, .sensitivity, .coarse_step; the readings search's in replicate.choices), and the
declared scenarios' overlays (:func:`scenario_errors`).  The schema is workflow/schemas/config.schema.yaml
with every figure's ``targets.<name>`` entry taken from its module's ``CONFIG_SCHEMA`` (:func:`schema`): one place per
figure.  :func:`resolve_all` adds the scenarios and the plans (what ``replicate.workflow_plan.build``
calls); :func:`main` is ``python -m replicate.checker``.  This module is the top floor of the check:
it imports the features, nothing imports it but the workflow, the tools and the tests.
"""
from __future__ import annotations

import copy
import functools
import sys
from dataclasses import dataclass, fields
from pathlib import Path

from . import choices, coarse_step, config, figures, plan, scenarios, sensitivity
from .base import (
    ROOT,
    ConfigError,
    config_arg_errors,
    merge,
    read_yaml,
    safe_name_error,
    size_error,
    without_removed,
)


@functools.lru_cache(maxsize=1)
def _schema() -> dict:
    doc = config.base_schema()
    entries = doc["properties"]["targets"]["properties"]
    for name, fig in figures.REGISTRY.items():
        if fig.CONFIG_SCHEMA is not None:
            entries[name] = dict(fig.CONFIG_SCHEMA, default=fig.CONFIG_SCHEMA.get("default", {}))
    return doc


def schema() -> dict:
    """The config's JSON schema: workflow/schemas/config.schema.yaml plus the ``targets.<name>``
    entry of every figure module that carries one (``CONFIG_SCHEMA``, replicate.figures).  A new copy
    each call."""
    return copy.deepcopy(_schema())


def semantic_errors(cfg: dict) -> list[str]:
    """What the schema cannot say, of the schema-valid ``cfg``: the core sections' checks, then each
    feature's check of its own section."""
    msgs = config.name_errors(cfg)
    if msgs:  # the later checks index chambers and runs by these names
        return msgs
    features = (figures.config_errors(cfg) + sensitivity.config_errors(cfg) + choices.readings_errors(cfg)
                + coarse_step.config_errors(cfg))
    return config.core_errors(cfg) + features


def load(raw: dict, scenarios: bool = True) -> dict:
    """Validate ``raw`` (as Snakemake merged it) and return a new dict with defaults filled in.
    ``scenarios=False`` skips the check of the declared scenarios' overlays (a scenario's own config,
    whose overlays the default's check has seen).  Raises ConfigError listing every problem found, the
    declared scenarios' once the configuration itself passes (each overlay is merged onto it: its own faults
    would be listed again per scenario, and the check of 16 overlays is most of a refusal's time)."""
    cfg = config.validated(raw, _schema())
    msgs = semantic_errors(cfg)
    msgs += scenario_errors(cfg) if scenarios and not msgs else []
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(capped(list(dict.fromkeys(msgs)))))
    return cfg


#: the most problems one refusal lists (issue 51: 1e5 unknown scenarios printed 100,001 lines)
MAX_LISTED = 40


def capped(msgs: list[str], limit: int = MAX_LISTED) -> list[str]:
    """``msgs``, the first ``limit`` of them and a line saying how many more."""
    return msgs if len(msgs) <= limit else msgs[:limit] + [f"... and {len(msgs) - limit} more problems like these"]


#: what a declared scenario's file may set: the reading (model, analysis) and, where a reading
#: needs finer frames than a figure records, that figure's target settings (its record interval)
SCENARIO_SECTIONS = ("model", "analysis", "targets", "experiments")


def scenario_errors(cfg: dict) -> list[str]:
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
    tiling: replicate.plan) is not its fault: a scenario that does not fit is left out of the
    run as unbuildable and named when asked for (replicate.scenarios.resolve), so a declared
    scenario never blocks results/ because of a user's own experiment."""
    merged = merge({k: v for k, v in cfg.items() if k != "scenarios"}, over)
    merged["scenarios"] = {}
    config.pop_derived(merged)
    sub = config.nonfinite(over) or config.schema_errors(merged, _schema())
    if not sub:
        merged["readings"].update(choices.readings_space(merged))
    return sub or [m for m in semantic_errors(merged) if m.startswith("config key model.")]


@dataclass(frozen=True, kw_only=True)
class Resolution(scenarios.Scenarios):
    """The scenarios of a workflow run with the roots it can build planned (what :func:`resolve_all`
    returns): a declared scenario that cannot be planned is in ``unbuildable`` and in neither map."""

    #: root -> its plan (replicate.plan), the roots in :func:`replicate.scenarios.resolve`'s order
    plans: dict
    #: root -> its validated config, the roots planned
    cfgs: dict


def resolve_all(raw: dict, base: dict) -> Resolution:
    """Every parse-time check of the workflow, in one place: what ``replicate.workflow_plan.build`` runs
    before any rule is defined, and what ``python -m replicate.checker`` runs (so the two agree).

    ``raw`` is Snakemake's merged config (``config.yaml`` + ``--configfile`` + ``--config``),
    ``base`` the raw ``config.yaml``.  Resolves the scenarios (replicate.scenarios.resolve:
    results/'s config validated first, then every declared one) and plans every root's runs
    (replicate.plan).  A declared scenario whose config or runs cannot be built is left out and
    named in ``unbuildable``; the active root's failing is a ConfigError.

    Returns a :class:`Resolution`."""
    big = size_error(raw)  # before anything walks it
    if big:
        raise ConfigError(f"invalid configuration:\n  {big}")
    # an override removes an experiment, chamber, scenario or choice by setting it to null (base.REMOVABLE)
    scen = scenarios.resolve(without_removed(raw), base, lambda raw, active: load(raw, scenarios=active))
    cfgs, plans = {}, {}
    # results/ last: a declared scenario whose runs cannot be built is left out of its sensitivity study too
    order = sorted(scen.configs, key=lambda r: r == scenarios.DEFAULT_ROOT)
    for root in order:
        cfg = scen.configs[root]
        try:
            plans[root] = plan.plan(cfg, sensitivity=root == scenarios.DEFAULT_ROOT,
                                     skip_scenarios=tuple(scen.unbuildable))
            cfgs[root] = cfg
        except ConfigError as err:
            name = scen.names[root]
            if name is None or root == scen.active:
                raise ConfigError(f"scenario {name!r}: {err}" if name else str(err)) from None
            scen.unbuildable[name] = str(err)
    keep = [r for r in scen.configs if r in plans]  # the roots in resolve()'s order (results/ first)
    return Resolution(**{f.name: getattr(scen, f.name) for f in fields(scen)},
                      plans={r: plans[r] for r in keep}, cfgs={r: cfgs[r] for r in keep})


def main(argv: list[str] | None = None) -> int:
    """``python -m replicate.checker [OVERRIDE.yaml ...] [--config scenario=NAME]``: check config.yaml
    merged with the overrides (in order, as ``--configfile`` merges them) exactly as the workflow
    will (:func:`resolve_all`), without running anything.

    Snakemake's own loader reports a YAML syntax error in a ``--configfile`` without the file or the
    line ("Config file is not valid JSON or YAML"); this names both.
    """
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
    flags = [a for a in args if a.startswith("-")]
    if flags:  # issue 52: '--bogus' was read as a file name
        print(f"unknown option {flags[0]!r}; usage: python -m replicate.checker [OVERRIDE.yaml ...] "
              "[--config scenario=NAME ...]", file=sys.stderr)
        return 2
    files = [ROOT / "config.yaml"] + [Path(a) for a in args]
    from snakemake.cli import parse_config  # --config values read as Snakemake reads them; a heavy import

    raw = [f"{k}={v}" for k, v in given.items()]
    given_raw = dict(given)
    dotted = [k for k in given if "." in k]  # the nested key it names (config.typed_config_values)
    try:
        # as Snakemake reads them, then the nested values typed as a --configfile types them (issue 52)
        plain = parse_config([p for p in raw if p.split("=", 1)[0] not in dotted])
        given = merge(plain, config.typed_config_values(raw))
    except ValueError as err:
        print(f"--config {' '.join(raw)}: {err}", file=sys.stderr)
        return 1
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
        r = resolve_all(merge(cfg, given), read_yaml(ROOT / "config.yaml"))  # deep, as Snakemake merges --config
    except (ConfigError, OSError) as e:
        print(e, file=sys.stderr)
        return 1
    p = r.plans[r.active]
    left = "".join(
        f"\n  scenario {n!r} cannot be built (left out of the run): {why.splitlines()[-1].strip()}"
        for n, why in r.unbuildable.items()
    )
    print(
        f"valid: {', '.join(map(str, files))} -> {r.active}: {len(p.experiments)} runs for {len(p.targets)} "
        f"targets{left}"
    )
    served = [s for s in p.substitutions if not s.startswith("sensitivity")]  # the study's own are by design
    if served:  # issue 52, item 3: add() folded these, so their figures' numbers rest on another run's rods
        print(f"  {len(served)} run(s) a figure asked for are another run of the same physics (replicate.plan.add; "
              "pass alone=True for a run that must be its own):\n    " + "\n    ".join(served))
    for k in dotted:  # Snakemake's own parser refuses a dotted key before the workflow runs
        section, _, leaf = k.partition(".")
        nested = "{" + ": {".join(leaf.split(".")) + f": {given_raw[k]}" + "}" * (leaf.count(".") + 1)
        print(f"  --config {k}={given_raw[k]}: snakemake takes it as --config '{section}={nested}' (its parser "
              "refuses a dotted key; docs/usage.md, \"A what-if\")")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
