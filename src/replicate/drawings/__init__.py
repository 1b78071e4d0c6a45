"""How each figure target is drawn: one module per target of :data:`replicate.figures.REGISTRY`,
named after it, holding ``draw(data, metrics) -> matplotlib Figure`` and ``Plot``, the type of the plot data it
reads (a ``replicate.plotdata.PlotData``: the file's arrays by attribute, checked against the file).

The drawing is kept apart from the measurement (``replicate.figures.<target>.measure``) so that each
rule's inputs are exactly the code it runs: restyling a panel reruns that figure's plot job only,
never its measurement or a sensitivity point (``replicate.workflow_plan.WorkflowPlan``: ``plot_src`` and
``measure_src``; ``tests/test_workflow.py`` checks both).  ``readings`` and ``sensitivity`` draw the
figures of the readings search and the sensitivity study (``replicate.figures.STUDIES``).
"""
from __future__ import annotations

from importlib import import_module
from pathlib import Path

HERE = Path(__file__).resolve().parent


def module_file(target: str) -> Path:
    """The file holding ``target``'s ``draw`` (a rule input of its plot job)."""
    return HERE / f"{target}.py"


def draw(target: str, data, metrics: dict, part: str = "main"):
    """``target``'s figure from its plot data (the file's arrays, read into the drawing's ``Plot``) and metrics
    JSON: its article figure (``main``) or, for
    a target with a SUPPLEMENT, its supplementary one (``supplement``: ``draw_supplement``)."""
    if not module_file(target).is_file():
        raise ValueError(f"target: got {target!r}, allowed: a target with a drawing module in {HERE}")
    mod = import_module(f".{target}", __name__)
    data = mod.Plot.from_arrays(data, source=f"{target}'s plot data")  # its typed plot data (replicate.plotdata)
    return mod.draw_supplement(data, metrics) if part == "supplement" else mod.draw(data, metrics)
