"""The paper's equations and sections are cited by their published numbers (issue 25, item 4)."""
import re
from pathlib import Path

import pytest

from replicate import paper

ROOT = Path(__file__).resolve().parents[1]
TEX = ROOT.parent / "shared" / "paper" / "kapadia-kudrolli.tex"
NUMBERING = paper.load()["numbering"]


def _files():
    out = [
        *ROOT.glob("src/**/*.py"),
        *ROOT.glob("workflow/**/*.py"),
        *ROOT.glob("workflow/**/*.smk"),
        ROOT / "Snakefile",
        *ROOT.glob("notebooks/*.py"),
        ROOT / "config.yaml",
        ROOT / "README.md",
        *ROOT.glob("docs/*.md"),
        ROOT / "workflow" / "paper_values.yaml",
    ]
    return [f for f in out if f.is_file()]


def test_no_latex_label_is_cited():
    eq = "|".join(re.escape(k) for k in NUMBERING["equations"])
    sec = "|".join(re.escape(k) for k in NUMBERING["sections"])
    cited = re.compile(rf"\bEqs?\.\s*\(?({eq})\)?(?![\w])|\bSec\.\s+({sec})\b")
    found = [f"{f.relative_to(ROOT)}: {m.group(0)}" for f in _files() for m in cited.finditer(f.read_text())]
    assert not found, found


@pytest.mark.skipif(not TEX.is_file(), reason="the paper's LaTeX source is not beside this checkout")
def test_the_numbers_are_the_sources():
    text = TEX.read_text()
    envs = list(re.finditer(r"\\begin\{(equation|align|eqnarray|gather|multline)\}", text))
    for label, number in NUMBERING["equations"].items():
        at = text.index(rf"\label{{eq:{label}}}")
        assert sum(e.start() < at for e in envs) == number, label
    main = text[: text.index(r"\appendix")]
    romans = ["I", "II", "III", "IV", "V", "VI", "VII"]
    for label, number in NUMBERING["sections"].items():
        at = main.index(rf"\label{{sec:{label}}}")
        secs = [m.start() for m in re.finditer(r"\\section\{", main) if m.start() < at]
        start = secs[-1]
        subs = [m.start() for m in re.finditer(r"\\subsection\{", main) if start < m.start() < at]
        assert f"{romans[len(secs) - 1]} {chr(ord('A') + len(subs) - 1)}" == number, label
