"""The figure contract (replicate.figures.Figure; issue 26, item 3)."""
import re
import types
from dataclasses import fields
from pathlib import Path

import pytest

from replicate import figures

ROOT = Path(__file__).resolve().parents[1]
CONTRACT = [f.name for f in fields(figures.Figure)][2:]


def test_every_registered_figure_is_a_checked_record():
    for name, fig in figures.REGISTRY.items():
        assert isinstance(fig, figures.Figure) and fig.name == name
        assert callable(fig.runs) and callable(fig.measure) and fig.SECTION and fig.CAPTION
        assert fig.module.__name__ == f"replicate.figures.{name}"


def test_a_module_missing_a_required_attribute_is_refused_by_name():
    mod = types.ModuleType("replicate.figures.broken")
    mod.SECTION, mod.CAPTION, mod.ANALYSED, mod.FRAMES = "s", "c", (), ()
    mod.runs = lambda cfg, add: {}
    with pytest.raises(TypeError, match=r"figure module replicate.figures.broken: missing measure"):
        figures.Figure.of("broken", mod)
    mod.measure = lambda p, A, F: ({}, {})
    fig = figures.Figure.of("broken", mod)
    assert fig.PAPER == () and fig.ROLE_NEEDS == {} and fig.outputs is None and not fig.USES_KERNEL


def test_no_figure_attribute_is_probed_outside_the_registry():
    """getattr/hasattr on a contract attribute anywhere in the package, the workflow or the notebooks
    would bypass the contract's defaults and its import-time check."""
    probe = re.compile(r"\b(?:getattr|hasattr)\([^)]*[\"'](%s)[\"']" % "|".join(CONTRACT))
    files = [*ROOT.glob("src/replicate/**/*.py"), *ROOT.glob("workflow/**/*.py"), *ROOT.glob("workflow/**/*.smk"),
             ROOT / "Snakefile", *ROOT.glob("notebooks/*.py")]
    assert len(files) > 40
    found = [f"{f.relative_to(ROOT)}: {m.group(0)}" for f in files for m in probe.finditer(f.read_text())]
    assert not found, found
