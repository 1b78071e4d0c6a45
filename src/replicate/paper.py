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
#: what a claim tests (only ``simulation`` results count in the headline; replicate.scorecard): a result of
#: the paper's simulations, a check of the model's own law, a consequence of the corner's mirror symmetry, or
#: our model's analogue of one of the paper's experimental figures (not a result the paper simulated)
CLASSES = ("simulation", "model_check", "symmetry_check", "analogue")
#: the kind of quantity: only ``scale`` and ``spread`` may carry a relative tolerance ("rel10")
KINDS = ("scale", "spread", "angle", "ordinal")


@lru_cache(maxsize=4)
def load(path: str | Path = PAPER_VALUES) -> dict:
    """The whole file, checked: unique ids, known comparisons."""
    doc = yaml.load(Path(path).read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506
    ids = [c["id"] for c in doc["claims"] + doc.get("context", []) + doc.get("beyond", [])]
    if len(ids) != len(set(ids)):
        raise ValueError(f"paper values: duplicate ids in {path}")
    claim_ids = {c["id"] for c in doc["claims"]}
    for c in doc["claims"]:
        if c["compare"] not in COMPARES:
            raise ValueError(f"paper values: claim {c['id']}: compare got {c['compare']!r}, allowed: {COMPARES}")
        for key, allowed in (("class", CLASSES), ("kind", KINDS)):
            if c.get(key) not in allowed:
                raise ValueError(f"paper values: claim {c['id']}: {key} got {c.get(key)!r}, allowed: {allowed}")
        if c["class"] != "simulation" and not c.get("class_why"):
            raise ValueError(f"paper values: claim {c['id']}: a {c['class']} needs class_why (what makes it one)")
        if c.get("twin_of") and c["twin_of"] not in claim_ids:
            raise ValueError(f"paper values: claim {c['id']}: twin_of {c['twin_of']!r} is not a claim id")
        if c.get("reference_metric") and not c.get("reference_independent"):
            raise ValueError(
                f"paper values: claim {c['id']}: a comparison with reference_metric needs reference_independent "
                "(why the two metrics' errors add in quadrature)"
            )
        if c["kind"] == "angle" and str(c.get("tolerance_reason", "")).startswith("rel10"):
            raise ValueError(
                f"paper values: claim {c['id']}: "
                "an angle takes an absolute tolerance (its mirror image would get another band), not rel10"
            )
    for tgt, roles in (doc.get("conditions") or {}).items():
        for role, cond in roles.items():
            bad = set(cond) - set(CONDITION_KEYS)
            if bad:
                raise ValueError(f"paper values: conditions.{tgt}.{role}: unknown keys {sorted(bad)}, allowed: "
                                 f"{CONDITION_KEYS}")
    return doc


#: what a target's claims may be conditioned on (replicate.figures.run_conditions writes them per run)
CONDITION_KEYS = ("shape", "size_mm", "Pe", "D_l")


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
