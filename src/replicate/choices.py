"""The choices the paper leaves open, declared once (``choices:`` in config.yaml).

Each choice names the config key it sets, what it is, what the paper says, whether it needs new runs
or only a re-analysis, its alternatives for the sensitivity study (``values``; one variant each,
one choice at a time) and, optionally, the readings search's grid (``search``: every value of it is
evaluated, in a full factorial with the other choices').  Derived
from here: the sensitivity study's variants (:func:`sensitivity_variants`, through
``replicate.plan``), the readings search's space (:func:`readings_space`, filled into
``readings.simulation`` / ``readings.analysis`` by :func:`replicate.config.validated`), and the check
that a declared scenario (a protocol) sets only keys that are choices or model/analysis keys.

A choice that only means something where another holds (the corner normal of the literal wall rule)
says so in ``applies`` (config key -> value, or a list of values) and ``applies_min`` (config key ->
its smallest value: the head rule's realisation at coarse steps only): elsewhere the readings search
keeps it at its default.

Adding a choice: one entry under ``choices:``, plus its implementation (the config key in
``workflow/schemas/config.schema.yaml`` and the code that reads it).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from . import paper
from .base import ConfigError, safe_name_error

NEEDS = ("runs", "analysis")
#: the readings search's dimension names for the choices whose readings format differs
_PAIR = "length_bounds_mm"  # {l_min_mm, l_max_mm} -> [lo, hi] in the readings search
#: the sampling value meaning "every frame of the run": a search value of sample_s besides the key's own
FRAMES = "frames"


def overlay(choice: dict, value) -> dict:
    """The config overlay that sets ``choice`` to ``value`` (with the keys it sets ``also``)."""
    out: dict = {}
    for key, v in [(choice["key"], value)] + list((choice.get("also") or {}).items()):
        node = out
        *head, last = key.split(".")
        for part in head:
            node = node.setdefault(part, {})
        node[last] = v
    return out


def _label(v) -> str:
    return f"{v:g}" if isinstance(v, (int, float)) and not isinstance(v, bool) else str(v)


def alternatives(choice: dict) -> list[tuple[str, str, object]]:
    """(variant name, label, value) of every alternative the sensitivity study tries."""
    vals = choice.get("values") or []
    labels = choice.get("labels") or {}
    if isinstance(vals, dict):
        return [(name, str(labels.get(name, _label(v))), v) for name, v in vals.items()]
    prefix = choice.get("variant", "")
    return [(f"{prefix}{_label(v)}", _label(v), v) for v in vals]


def sensitivity_variants(cfg: dict) -> list[tuple[str, str, str, dict]]:
    """(variant name, what is varied, its label, overlay) for every alternative of every choice, in
    the order of ``choices:``."""
    return [
        (name, c["what"], label, overlay(c, v)) for c in cfg["choices"].values() for name, label, v in alternatives(c)
    ]


def readings_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``readings:`` (the search's section, checked here beside its space so
    that the checker needs nothing of replicate.readings): known claim ids, Pe_main in the sweep, runs
    longer than the burn-in, lane bounds in order."""
    rc = cfg["readings"]
    msgs = []
    ids = {c["id"] for c in paper.load()["claims"]}
    for key in ("calibration", "validation"):
        for i in rc[key]:
            if i not in ids:
                msgs.append(f"config key readings.{key}: got {i!r}, allowed: a claim id of workflow/paper_values.yaml")
    r = rc["runs"]
    if r["Pe_main"] not in r["Pe"]:
        msgs.append(
            f"config key readings.runs.Pe_main: got {r['Pe_main']!r}, allowed: one of readings.runs.Pe {r['Pe']}"
        )
    # durations are rounded up to whole frames and sampling intervals to whole frames
    # (whole_frames, record_interval), and the burn-in ends at the first frame at or after it:
    # what is left to check is that a run outlasts it
    burn = cfg["analysis"]["burn_in_s"]
    for sec in ("screening", "refine"):
        if rc[sec]["shard_duration_s"] <= burn:
            msgs.append(
                f"config key readings.{sec}.shard_duration_s: got {rc[sec]['shard_duration_s']!r}, allowed: "
                f"longer than analysis.burn_in_s={burn}"
            )
    if rc["refine"]["min_lanes"] > rc["refine"]["max_lanes"]:
        msgs.append(
            f"config key readings.refine.min_lanes: got {rc['refine']['min_lanes']!r}, allowed: "
            f"at most readings.refine.max_lanes={rc['refine']['max_lanes']}"
        )
    return msgs


def readings_space(cfg: dict) -> dict:
    """The readings search's space: ``{"simulation": {dim: grid}, "analysis": {dim: grid}}``
    from every choice with a ``search``; the dimension is the choice's name."""
    out = {"simulation": {}, "analysis": {}}
    for name, c in cfg["choices"].items():
        s = c.get("search")
        if s is None:
            continue
        grid = list(s)
        if name == _PAIR:
            grid = [[float(b["l_min_mm"]), float(b["l_max_mm"])] for b in grid]
        out["simulation" if c["needs"] == "runs" else "analysis"][name] = grid
    return out


@dataclass(frozen=True)
class AnalysisField:
    """One field of a screened reading's analysis (``replicate.readings.design.SearchSpace`` iterates over
    them: the grid, the same computation once, the reading key, the tables' columns, the protocol writer
    and the summary's statements).  A new searched analysis choice whose value is the config key's own is
    one entry: ``AnalysisField("<key>", grid="<choice>", label=..., key=<next>, column=<next>)`` (and the
    screening's stays computed under it: ``replicate.readings.screening.stays_grid`` refuses a field it does
    not compute)."""

    #: the field's name, the config key ``analysis.<name>`` a protocol sets
    name: str
    #: the search dimension (the choice under ``choices:``) whose grid gives its values; None: made from
    #: the fields before it (:attr:`derive`)
    grid: str | None = None
    #: how its value is made (``replicate.readings.design.DERIVATIONS``); None: the grid value (a number
    #: as a float).  A derived value can make two grid values one computation: their grid values are then
    #: listed in the reading's ``stands_for``
    derive: str | None = None
    #: the summary's name of its dimension
    label: str = ""
    #: its place in the reading key (what identifies a reading across screenings); None: not in it
    key: int | None = None
    #: its place among the tables' columns (table.csv, refined.csv); None: not a column
    column: int | None = None
    #: whether a protocol (a scenario made from a reading) sets it: every field but a derived count
    protocol: bool = True

    @property
    def listed(self) -> bool:
        """Whether its grid values are listed in ``stands_for`` (it may merge grid values: derived, or
        outside the key), not only its value in the reading's analysis."""
        return self.grid is not None and (self.derive is not None or self.key is None)


#: a screened reading's analysis, field by field, in the order a row carries them (the screens' bytes:
#: the record's digests rest on this order; the key's and the columns' orders are the ``key`` and
#: ``column`` places, kept as the record's tie-breaks and the tables have them)
SEARCHED_ANALYSIS = (
    AnalysisField("sample_interval_s", grid="sample_s", derive="whole_frames", label="sampling (s)", key=0, column=0),
    AnalysisField("stay_end_rule", derive="min_exit_rule"),  # the min_exit_s choice's ``also``
    AnalysisField("min_exit_s", grid="min_exit_s", label="minimum exit (s; 0: any exit)", column=1),
    AnalysisField("d_c_mm", grid="d_c_mm", label="d_c (mm)", key=2, column=3),
    AnalysisField("merged_exits", derive="merged_exit_lengths", key=1, column=2, protocol=False),
)
#: the analysis dimensions that are fit methods (of the held-out claims only)
FIT_DIMENSIONS = ("tau_fit", "psi_fit")
#: the readings search's dimensions, the one list of them (replicate.readings derives its cells, its
#: D_l variants and its fit methods from these): a choice with a ``search`` must be one of them
READINGS_DIMENSIONS = {
    "simulation": ("dt_s", "sliding", "wall_rule", "corner_normal", "head_rule_realisation", "length_bounds_mm",
                   "dt_follows_length"),
    "analysis": tuple(f.grid for f in SEARCHED_ANALYSIS if f.grid) + FIT_DIMENSIONS,
}
#: the search dimensions whose grid may say FRAMES (rounded up to whole frames: every frame at the smallest)
FRAMED = tuple(f.grid for f in SEARCHED_ANALYSIS if f.derive == "whole_frames")
#: the simulation dimensions that shape only the D_l run (its length bounds, its step), not a cell
DL_RUN_DIMENSIONS = ("length_bounds_mm", "dt_follows_length")


#: the most values one search dimension may have (a long grid made planning, which every target pays, slow
#: and memory-hungry; measured: docs/performance.md, "Measured costs behind design choices");
#: the product over dimensions is bounded by the readings search itself
MAX_GRID = 32
#: the most cells of the readings search's full factorial (the product of its grids' lengths: an upper
#: bound on what the ``applies`` conditions leave), simulation cells and readings (with the analysis
#: grids).  Each value of MAX_GRID is small, but ten of them multiply: config.yaml's grids make 1152 and
#: 576000; the bounds leave about 3.5 and 17 times that, so a search never plans for minutes.
MAX_FACTORIAL = {"simulation cells": 4096, "readings": 10_000_000}


def errors(cfg: dict, leaf_schema) -> list[str]:
    """Every problem of ``choices:``: an unknown config key, ``needs`` that does not match the key's
    section, an alternative the key's schema refuses (``leaf_schema(key)`` -> its JSON schema or None),
    a search dimension the readings search does not know, or one it needs that is missing."""
    msgs = []
    for name, c in cfg["choices"].items():
        where = f"config key choices.{name}"
        section = c["key"].split(".")[0]
        if section not in ("model", "analysis"):
            msgs.append(f"{where}.key: got {c['key']!r}, allowed: a key of the model or analysis section")
            continue
        if (c["needs"] == "runs") != (section == "model"):
            why = (
                "(a model key needs new runs)" if section == "model" else "(an analysis key re-analyses the same runs)"
            )
            msgs.append(
                f"{where}.needs: got {c['needs']!r}, allowed: {'runs' if section == 'model' else 'analysis'} {why}"
            )
        sub = leaf_schema(c["key"])
        if sub is None:
            msgs.append(f"{where}.key: got {c['key']!r}, allowed: a config key of the schema")
            continue
        vals = c.get("values")
        twice = [v for i, v in enumerate(vals) if v in vals[:i]] if isinstance(vals, list) else []
        if twice:  # issue 51: [2.0, 2.0] ran the same variant twice (30 jobs)
            msgs.append(f"{where}.values: got {twice[0]!r} twice, allowed: each value once (each value is a variant "
                        "of the sensitivity study)")
        for vname, _, v in alternatives(c):
            # a variant's name becomes part of its runs' names (sens_<variant>_pe13): a path component
            bad = safe_name_error(
                vname, f"choices.{name}.{'values' if isinstance(c.get('values'), dict) else 'variant'}", max_len=64
            )
            if bad:
                msgs.append(bad + f" (the name of the sensitivity variant for value {v!r})")
                continue
            why = sub(v)
            if why:
                msgs.append(f"{where}.values ({vname}): got {v!r}, allowed: {why}")
        for field in ("applies", "applies_min"):
            for akey, aval in (c.get(field) or {}).items():
                asub = leaf_schema(akey)
                if asub is None:
                    msgs.append(f"{where}.{field}: got key {akey!r}, allowed: a config key of the schema")
                else:  # a value the key cannot take (one of a list of them): the dimension would apply nowhere
                    for v in aval if isinstance(aval, list) and field == "applies" else [aval]:
                        if asub(v):
                            msgs.append(f"{where}.{field}.{akey}: got {v!r}, allowed: {asub(v)}")
        grid = c.get("search") or []
        for v in grid:  # every grid value a value the key accepts ("frames": every frame)
            why = None if (v == FRAMES and name in FRAMED) else sub(v)
            if why:
                msgs.append(f"{where}.search: got {v!r}, allowed: {why}")
        seen = [v for i, v in enumerate(grid) if v in grid[:i]]  # 2 and 2.0 are equal: one value, evaluated twice
        if seen:
            msgs.append(f"{where}.search: got {seen[0]!r} twice, allowed: each value once")
        if len(grid) > MAX_GRID:
            msgs.append(f"{where}.search: got {len(grid)} values, allowed: "
                        f"at most {MAX_GRID} (the search is a full factorial: every value multiplies its size)")
        if c.get("search") is not None:
            dims = READINGS_DIMENSIONS["simulation" if c["needs"] == "runs" else "analysis"]
            if name not in dims:
                msgs.append(
                    f"{where}.search: the readings search has no dimension {name!r}, allowed: "
                    f"a choice named one of {list(dims)}"
                )
    sizes = {kind: math.prod(len(cfg["choices"][d].get("search") or [None]) for d in dims if d in cfg["choices"])
             for kind, dims in READINGS_DIMENSIONS.items()}
    for kind, bound in MAX_FACTORIAL.items():
        n = sizes["simulation"] * (sizes["analysis"] if kind == "readings" else 1)
        if n > bound:
            msgs.append(f"config key choices (the readings search's grids): got {n} {kind} in their full factorial, "
                        f"allowed: at most {bound} (MAX_FACTORIAL, planned by every target before any job)")
    have = {n for n, c in cfg["choices"].items() if c.get("search") is not None}
    for kind, dims in READINGS_DIMENSIONS.items():
        for d in dims:
            if d not in have:
                msgs.append(
                    f"config key choices.{d}.search: missing, allowed: "
                    f"a grid (the readings search's {kind} dimension {d!r})"
                )
    return msgs


def check(cfg: dict, leaf_schema) -> None:
    msgs = errors(cfg, leaf_schema)
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))
