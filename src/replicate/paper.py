"""The paper's numbers, from one file: ``workflow/paper_values.yaml``.

Claims (``claims:``) are what the scorecard and the tolerance tests compare with our metrics;
context (``context:``) are the experiment's numbers the figures draw beside the model's.  The
figures, the scorecard, the sensitivity study and the tests all read them here, by id.
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import yaml

PAPER_VALUES = Path(__file__).resolve().parents[2] / "workflow" / "paper_values.yaml"
COMPARES = ("value", "below", "above", "same", "qualitative")


@lru_cache(maxsize=4)
def load(path: str | Path = PAPER_VALUES) -> dict:
    """The whole file, checked: unique ids, known comparisons."""
    doc = yaml.load(Path(path).read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506
    ids = [c["id"] for c in doc["claims"] + doc.get("context", []) + doc.get("beyond", [])]
    if len(ids) != len(set(ids)):
        raise ValueError(f"paper values: duplicate ids in {path}")
    for c in doc["claims"]:
        if c["compare"] not in COMPARES:
            raise ValueError(f"paper values: claim {c['id']}: compare got {c['compare']!r}, allowed: {COMPARES}")
    return doc


def entry(id_: str) -> dict:
    """The claim or context entry ``id_``."""
    for c in load()["claims"] + load().get("context", []):
        if c["id"] == id_:
            return c
    raise KeyError(f"paper value {id_!r}: not in {PAPER_VALUES}")


def value(id_: str) -> float:
    """The paper's number of claim or context entry ``id_``."""
    v = entry(id_)["paper"]
    if v is None:
        raise ValueError(f"paper value {id_!r}: the paper gives no number (a qualitative claim)")
    return float(v)


def spread(id_: str) -> float | None:
    """The +- the paper quotes with ``id_`` (a context entry's ``pm``; a claim's tolerance when it
    is the paper's own spread), else None."""
    e = entry(id_)
    return e.get("pm", e.get("tolerance"))
