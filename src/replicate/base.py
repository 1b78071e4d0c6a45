"""The package's ground floor: what every other module may import, importing nothing of the project.

The config error, reading one YAML file, the deep merge of overrides, the whole-multiple test of
intervals, the repository root, and what makes a name a safe path component.  Everything above
(config validation, the plan, the scenarios, the figures) imports from here, so no import of a
helper can close a loop (``tests/test_imports.py`` checks the package's import graph, imports
inside functions included).
"""
from __future__ import annotations

import copy
import re
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]


class ConfigError(ValueError):
    """An invalid configuration: the message names the key, the value and what is allowed."""


#: most aliases (``*name``) one config file may hold: a file of nested aliases (a "billion laughs")
#: expands exponentially when merged and validated; a config needs none
MAX_ALIASES = 100
_SEXAGESIMAL = re.compile(r"[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?")
_OCTAL = re.compile(r"[-+]?0[0-9_]+")


#: libyaml's parser where PyYAML was built with it (five to ten times faster on config.yaml), the
#: pure-Python one otherwise: the same documents and error marks (libyaml words its messages its own way)
_SAFE = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _StrictLoader(_SAFE):
    """YAML's safe loader, refusing what YAML 1.1 reads silently otherwise: a key given twice in one
    mapping (the last one would win), sexagesimal numbers (``1:40`` read as 100) and leading-zero
    octals (``012`` read as 10).  Each refusal carries the line (ConstructorError, problem_mark)."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None,
                    None,
                    f"the key {key!r} is given twice in one mapping (first on line {seen[key] + 1}): "
                    "YAML would keep the last silently",
                    key_node.start_mark,
                )
            seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep)

    def _number(self, node, kind):
        text = str(node.value)
        if _SEXAGESIMAL.fullmatch(text) or (kind == "int" and _OCTAL.fullmatch(text) and text.strip("+-0_")):
            raise yaml.constructor.ConstructorError(
                None,
                None,
                f"{text!r} is read by YAML 1.1 as a base-60 or octal number; "
                f"write the number in decimal, or quote it for a string",
                node.start_mark,
            )
        return (self.construct_yaml_int if kind == "int" else self.construct_yaml_float)(node)


_StrictLoader.add_constructor("tag:yaml.org,2002:int", lambda loader, node: loader._number(node, "int"))
_StrictLoader.add_constructor("tag:yaml.org,2002:float", lambda loader, node: loader._number(node, "float"))


def read_yaml(path) -> object:
    """Parse one YAML file strictly (:class:`_StrictLoader`, at most :data:`MAX_ALIASES` aliases); a
    syntax error or a refusal becomes a ConfigError naming the file, the line and the column."""
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    try:
        aliases = (
            sum(isinstance(t, yaml.AliasToken) for t in yaml.scan(text, Loader=_SAFE)) if "*" in text else 0
        )
        if aliases > MAX_ALIASES:
            raise ConfigError(
                f"{path}: {aliases} YAML aliases, allowed: at most {MAX_ALIASES} (nested aliases expand exponentially)"
            )
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 -- a safe loader
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{path}, line {mark.line + 1}, column {mark.column + 1}" if mark is not None else str(path)
        raise ConfigError(f"{where}: not valid YAML: {getattr(e, 'problem', None) or e}") from None


def merge(base: dict, over: dict) -> dict:
    """``over`` deep-merged into a copy of ``base`` (as Snakemake merges --configfile files)."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


#: Sections whose entries an override may remove by giving ``null`` (``scenarios: {search_best: null}``):
#: a deep merge can add and change, never drop.
REMOVABLE = ("experiments", "chambers", "scenarios", "choices")


def without_removed(cfg: dict) -> dict:
    """``cfg`` without the entries set to ``null`` in the sections of :data:`REMOVABLE`."""
    out = dict(cfg)
    for sec in REMOVABLE:
        if isinstance(out.get(sec), dict) and any(v is None for v in out[sec].values()):
            out[sec] = {k: v for k, v in out[sec].items() if v is not None}
    return out


def multiple(x: float, of: float) -> bool:
    """Whether ``x`` is a whole multiple (>= 1) of ``of``, to a relative 1e-9."""
    n = x / of
    return abs(n - round(n)) <= 1e-9 * max(1.0, n) and round(n) >= 1


#: longest run name, a generated one or a user's experiment (it becomes a file name's stem)
RUN_NAME_MAX = 100

#: A name that becomes one path component (a scenario's folder): letters, digits, ``_ . -``, at
#: most 64 characters, not ``.`` or ``..`` and not starting with a dot (no hidden folders).
SAFE_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]{0,63}")
_SAFE_CHARS = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")


def safe_name_error(name, key: str, max_len: int = 64) -> str | None:
    """Why ``name`` (found at config key ``key``) is no safe path component, or None: a string of
    1-``max_len`` characters from [A-Za-z0-9_.-], not starting with '.' (64 for a scenario, whose
    name becomes a folder under results/scenarios/; 100 for a run or a chamber)."""
    if isinstance(name, str) and len(name) <= max_len and _SAFE_CHARS.fullmatch(name):
        return periodic_error(name, key)
    return (
        f"config key {key}: got {name!r}, allowed: a name of 1-{max_len} characters from [A-Za-z0-9_.-], "
        "not starting with '.' (names become file and folder names under results/: no '/', no '..', no spaces, "
        "a string)"
    )


def periodic_error(name: str, key: str) -> str | None:
    """Why Snakemake would refuse ``name`` as (the end of) a wildcard value, or None: a name that ends
    in one substring repeated 20 times or more ('aaaa...', 'abab...') is taken for a cyclic rule
    (PeriodicWildcardError) once the DAG is built, after the checker said yes.  Asked of Snakemake's
    own detector, imported only for a name long enough to be periodic (its 20-repeat minimum)."""
    if len(name) < 20:
        return None
    from snakemake.io import PeriodicityDetector

    rep = PeriodicityDetector().is_periodic(name)
    if rep is None:
        return None
    return (f"config key {key}: got {name!r}, allowed: "
            "a name that does not end in one substring repeated 20 times or more "
            f"(it ends in {rep!r} repeated; Snakemake takes such a wildcard value for a cycle: PeriodicWildcardError)")


#: the most values (mappings, lists and leaves) a configuration may expand to: YAML aliases share one
#: value, so a file of few aliases can stand for 10^8 of them, which any walk of the config expands
MAX_CONFIG_VALUES = 1_000_000


def expanded_size(tree, memo: dict | None = None) -> int:
    """How many values ``tree`` holds once every shared (aliased) part is counted where it is used,
    computed without expanding it (each shared part sized once)."""
    memo = {} if memo is None else memo
    if not isinstance(tree, (dict, list)):
        return 1
    if id(tree) in memo:
        return memo[id(tree)]
    memo[id(tree)] = 1  # (a part inside itself counts once)
    items = tree.values() if isinstance(tree, dict) else tree
    memo[id(tree)] = n = 1 + sum(expanded_size(v, memo) for v in items)
    return n


def _shared(tree, seen: set | None = None) -> bool:
    """Whether a part of ``tree`` appears in it more than once (a YAML alias)."""
    seen = set() if seen is None else seen
    if not isinstance(tree, (dict, list)):
        return False
    if id(tree) in seen:
        return True
    seen.add(id(tree))
    return any(_shared(v, seen) for v in (tree.values() if isinstance(tree, dict) else tree))


def _largest(tree, path=()) -> tuple[int, str]:
    """The longest list or mapping of ``tree`` (a tree without shared parts) and its dotted key."""
    if not isinstance(tree, (dict, list)):
        return 0, ""
    items = tree.items() if isinstance(tree, dict) else enumerate(tree)
    best = (len(tree), ".".join(map(str, path)) or "(top level)")
    for k, v in items:
        if isinstance(v, (dict, list)):
            best = max(best, _largest(v, path + (k,)), key=lambda b: b[0])
    return best


def size_error(tree, where: str = "the configuration") -> str | None:
    n = expanded_size(tree)
    if n <= MAX_CONFIG_VALUES:
        return None
    if _shared(tree):  # the cause is the aliases, not a long list (issue 51: the message named aliases always)
        why = "YAML aliases repeat a value where they are used"
    else:
        size, key = _largest(tree)
        why = f"its longest list is {key}, with {size:,} values"
    return f"{where}: expands to {n:,} values ({why}), allowed: at most {MAX_CONFIG_VALUES:,}"


def config_arg_errors(argv: list[str]) -> list[str]:
    """What is wrong with the ``--config scenario=VALUE`` pairs of a command line as typed: a value
    Snakemake reads as a number that does not print back as typed (``010`` is 10, ``1e3`` 1000.0), so
    that two spellings would share a folder or a name would change on the way."""
    out = []
    for a in argv:
        if a.startswith("scenario=") and len(a) > len("scenario="):
            raw = a.split("=", 1)[1]
            for kind in (int, float):
                try:
                    v = kind(raw)
                except ValueError:
                    continue
                if str(v) != raw:
                    out.append(f"config key scenario: got {raw!r}, allowed: a name Snakemake reads back as typed "
                               f"({raw!r} is read as the number {v!r}: start the name with a letter)")
                break
    return out


def differences(base, over, path=()) -> list[str]:
    """Dotted config keys whose values differ between ``base`` and ``over`` (leaves only)."""
    if isinstance(base, dict) and isinstance(over, dict):
        out = []
        for k in sorted(set(base) | set(over), key=str):
            if k not in over or k not in base:
                out.append(".".join(map(str, path + (k,))))
            else:
                out += differences(base[k], over[k], path + (k,))
        return out
    return [] if base == over else [".".join(map(str, path)) or "(top level)"]
