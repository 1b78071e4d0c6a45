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


def test_every_figure_the_workflow_draws_is_in_the_registry():
    """Figure targets (REGISTRY) and study figures (STUDIES): each results/figures/<name>.png a rule
    writes is one of them, and each study figure's rule writes its png and finds its drawing."""
    rules = {f: f.read_text() for f in ROOT.glob("workflow/rules/*.smk")}
    written = {m for text in rules.values() for m in re.findall(r"results/figures/([A-Za-z0-9_]+)\.png", text)}
    assert written, "no rule writes a named figure: the pattern no longer matches the rule files"
    assert written <= set(figures.STUDIES) | set(figures.REGISTRY), written - set(figures.STUDIES)
    for name, study in figures.STUDIES.items():
        assert isinstance(study, figures.StudyFigure) and study.name == name and study.CAPTION
        assert study.SECTION is None or study.SECTION in {f.SECTION for f in figures.REGISTRY.values()} | {
            "sensitivity"
        }
        assert callable(study.drawer()) and study.drawing_file().is_file()
        block = [t for t in rules.values() if re.search(rf"^rule {study.rule}:", t, re.M)]
        assert len(block) == 1, f"{name}: rule {study.rule} not found once"
        body = block[0].split(f"rule {study.rule}:", 1)[1].split("\nrule ", 1)[0]
        assert f"results/figures/{name}.png" in body, f"rule {study.rule} does not write {name}.png"


def test_a_study_figure_without_its_drawing_is_refused_by_name():
    broken = figures.StudyFigure("x", None, "c", "readings", "readings", draw="no_such_function")
    with pytest.raises(TypeError, match=r"study figure x: replicate.drawings.readings has no function no_such_"):
        broken.drawer()


def test_captions_say_the_runs_chamber_and_pe():
    """Issue 38: a caption names the chamber and Pe of the run it shows, not the paper's 40 mm and 13."""
    for t in figures.REGISTRY:  # every caption's fields are known ones (format_map raises otherwise)
        figures.caption(t)
    assert "40 mm square" in figures.caption("fig5")
    runs = {"sweep": [{"shape": "square", "size_mm": 60.0, "Pe": 1.0, "D_l": 0.0}]}
    assert "60 mm square" in figures.caption("fig5", runs) and "40 mm" not in figures.caption("fig5", runs)
    run = {"run": [{"shape": "square", "size_mm": 25.0, "Pe": 30.0, "D_l": 0.0}]}
    assert "25 mm square at Pe = 30" in figures.caption("fig3b", run)


def test_a_measurement_takes_its_params_in_parts():
    """Issue 52: measure_target's params are one Snakemake param per part (workflow/scripts/measure.py's PARTS),
    so that "Params have changed" prints the part that changed: one dict of every run's spec printed 15 kB for a
    changed d_c."""
    rules = (ROOT / "workflow" / "rules" / "analyse.smk").read_text()
    block = rules[rules.index("rule measure_target:"):]
    block = block[block.index("    params:"):block.index("    script:")]
    names = tuple(re.findall(r"^\s{8}(\w+)=", block, flags=re.M))
    script = (ROOT / "workflow" / "scripts" / "measure.py").read_text()
    parts = re.search(r"^PARTS = (\(.*?\))$", script, flags=re.M).group(1)
    assert names == eval(parts) and len(names) == 8, (names, parts)
