"""Validated means it builds, by property (issue 27): Hypothesis draws overrides from the schema.

Each example overrides one to three keys of ``config.yaml`` + ``tests/tiny.yaml`` with values drawn
from what the schema says of the key (workflow/schemas/checker.schema.yaml): numbers at, just inside
and just outside their bounds, zero, negatives, huge values, whole-number floats where an integer is
asked for, values of the wrong type, names (good, too long, with a path in them), lists (empty, one
item, duplicates), and polygons.  The property: the workflow's own parse-time check
(``checker.resolve_all``, what ``snakemake`` and ``python -m replicate.checker`` run) either accepts
the config or refuses it with a ConfigError that names a key it was given; nothing else is raised.

Examples: ``REPLICATE_HYPOTHESIS_EXAMPLES`` (default 200, the CI's share: about 30 s on the 2-core
machine).  With ``REPLICATE_HYPOTHESIS_BUILD=1`` every accepted example is also built: ``snakemake
-n all_figures`` and a real build of ``fig3cd`` (minutes per example; for a campaign, not for CI).
"""
from __future__ import annotations

import copy
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
import yaml

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, event, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from replicate import checker  # noqa: E402
from replicate.base import ROOT, ConfigError, merge, read_yaml  # noqa: E402

EXAMPLES = int(os.environ.get("REPLICATE_HYPOTHESIS_EXAMPLES", "200"))
BUILD = os.environ.get("REPLICATE_HYPOTHESIS_BUILD") == "1"

BASE = read_yaml(ROOT / "config.yaml")
TINY = merge(BASE, read_yaml(ROOT / "tests" / "tiny.yaml"))
SCHEMA = checker.schema()


def _deref(sch: dict) -> dict:
    while "$ref" in sch:
        ref = sch["$ref"].rsplit("/", 1)[-1]
        sch = dict(SCHEMA["definitions"][ref], **{k: v for k, v in sch.items() if k != "$ref"})
    if "oneOf" in sch:
        sch = _deref(sch["oneOf"][0])
    return sch


def _leaves(sch: dict, path: tuple, cfg) -> list[tuple[tuple, dict]]:
    """(key path, leaf schema) of every scalar or list key, mapping keys taken from the config."""
    sch = _deref(sch)
    if "properties" in sch or isinstance(sch.get("additionalProperties"), dict):
        out = []
        for k, sub in sch.get("properties", {}).items():
            out += _leaves(sub, path + (k,), cfg.get(k, {}) if isinstance(cfg, dict) else {})
        extra = sch.get("additionalProperties")
        if isinstance(extra, dict) and isinstance(cfg, dict):
            for k in cfg:
                if k not in sch.get("properties", {}):
                    out += _leaves(extra, path + (k,), cfg[k])
        return out or [(path, sch)]
    return [(path, sch)]


LEAVES = [lp for lp in _leaves(SCHEMA, (), TINY) if lp[0]]

NAMES = st.sampled_from(
    ["ok_name", "a.b-c", "", "../../outside", "x" * 101, "bad name", "two\nlines", "/abs"]
) | st.sampled_from(sorted(TINY["chambers"]) + sorted(TINY["experiments"]))


def _number(sch: dict, integer: bool):
    lo = sch.get("minimum", sch.get("exclusiveMinimum"))
    hi = sch.get("maximum", sch.get("exclusiveMaximum"))
    special = [0, -1, 1, 2, 1e-9, 1e9, 3]
    for b in (lo, hi):
        if b is not None:
            special += [b, b + 1, b - 1] if integer else [b, b * (1 + 1e-9) + 1e-12, b * (1 - 1e-9) - 1e-12, b + 0.5]
    whole = st.sampled_from([float(x) for x in special if float(x).is_integer()])  # 2.0 where an integer is asked
    if integer:
        return st.sampled_from(special).map(int) | st.integers(-2, 10**6) | whole
    return st.sampled_from(special).map(float) | st.floats(min_value=-1e3, max_value=1e4, allow_nan=False) | whole


def _value(sch: dict, depth: int = 0):
    sch = _deref(sch)
    t = sch.get("type")
    t = t[0] if isinstance(t, list) else t
    wrong = st.sampled_from([None, "text", True, [], {}])
    if "enum" in sch:
        return st.sampled_from(sch["enum"]) | st.just("not_an_option")
    if t in ("number", "integer"):
        return _number(sch, t == "integer") | (wrong if depth == 0 else st.nothing())
    if t == "boolean":
        return st.booleans() | st.just("yes")
    if t == "string":
        return NAMES
    if t == "array":
        item = _value(sch.get("items", {}), depth + 1)
        return st.lists(item, min_size=0, max_size=4) | st.lists(item, min_size=1, max_size=2).map(lambda v: v + v)
    if t == "object" or "properties" in sch:
        return st.just({}) | wrong
    return wrong


def _polygon():
    pt = st.tuples(st.floats(-60, 60, allow_nan=False), st.floats(-60, 60, allow_nan=False)).map(list)
    return st.lists(pt, min_size=3, max_size=7)


@st.composite
def overrides(draw):
    over: dict = {}
    keys = []
    for _ in range(draw(st.integers(1, 3))):
        path, sch = draw(st.sampled_from(LEAVES))
        if path[:1] == ("chambers",) and path[-1] == "vertices":
            value = draw(_polygon())
        else:
            value = draw(_value(sch))
        node = over
        for k in path[:-1]:
            node = node.setdefault(k, {}) if isinstance(node.get(k, {}), dict) else node
        node[path[-1]] = value
        keys.append(path)
    return over, keys


def _check(over: dict) -> dict | None:
    """resolve_all on the merged config: its result, or None when refused cleanly."""
    cfg = merge(copy.deepcopy(TINY), copy.deepcopy(over))
    try:
        return checker.resolve_all(cfg, BASE)
    except ConfigError as e:
        assert str(e).strip(), "an empty refusal"
        return None


def _named(msg: str, keys: list[tuple]) -> bool:
    return any(str(k) in msg for path in keys for k in path[-2:])


@settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(overrides())
def test_every_drawn_override_is_accepted_or_refused_by_name(drawn):
    over, keys = drawn
    cfg = merge(copy.deepcopy(TINY), copy.deepcopy(over))
    try:
        r = checker.resolve_all(cfg, BASE)
    except ConfigError as e:
        msg = str(e)
        assert msg.strip(), "an empty refusal"
        assert _named(msg, keys), f"the refusal names none of the keys given {keys}:\n{msg[:1500]}"
        event("refused")
        return
    event("accepted")
    assert r.plans[r.active].experiments, "accepted, but plans no run"
    for spec in r.plans[r.active].experiments.values():
        assert all(math.isfinite(float(spec[k])) for k in ("shard_duration_s", "record_interval_s")), spec
    if BUILD:
        _build(over)


def _build(over: dict) -> None:
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / "over.yaml"
        f.write_text(yaml.safe_dump(over))
        clone = Path(d) / "clone"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        files = [str(ROOT / "tests" / "tiny.yaml"), str(f)]
        for cmd in (["-n", "all_figures"], ["fig3cd"]):
            r = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", *cmd, "--configfile", *files],
                               cwd=clone, capture_output=True, text=True)
            assert r.returncode == 0, f"{over}: snakemake {' '.join(cmd)} failed:\n{(r.stdout + r.stderr)[-3000:]}"
