"""The article's discussion tables (replicate.discussion) and its PDF (replicate.typeset), on
numbers made by hand."""

import pytest

from replicate import discussion, sensitivity, typeset


def _m(v, lo=None, hi=None):
    return {"value": v, "ci_low": v * 0.95 if lo is None else lo, "ci_high": v * 1.05 if hi is None else hi}


def test_pe_matches_applies_the_scorecards_rule_and_finds_where_tau_b_crosses():
    rows = [
        {"Pe": 4.0, "tau_a": _m(2.0), "tau_b": None, "tau_ratio": None},
        {"Pe": 13.0, "tau_a": _m(8.0), "tau_b": _m(11.0), "tau_ratio": _m(1.4)},
        {"Pe": 30.0, "tau_a": _m(9.0), "tau_b": _m(44.0), "tau_ratio": _m(4.9)},
        {"Pe": 45.0, "tau_a": _m(15.0, 14.0, 16.0), "tau_b": _m(68.0), "tau_ratio": _m(7.9)},
    ]
    bands = {"tau_a": (13.5, 16.5), "tau_b": (52.2, 63.8)}
    bands["tau_ratio"] = discussion.ratio_band(bands["tau_a"], bands["tau_b"])
    assert bands["tau_ratio"] == pytest.approx((52.2 / 16.5, 63.8 / 13.5))
    got = discussion.pe_matches(rows, bands)
    assert got["inside"]["tau_a"] == [45.0] and got["not_excluded"]["tau_b"] == []
    assert got["missing"]["tau_b"] == [4.0] and got["all_not_excluded"] == []
    assert got["tau_b_crossing"]["pe"] == (30.0, 45.0)
    assert got["spans"]["tau_a"] == (8.0, 15.0)
    rows[2]["tau_b"] = _m(58.0, 50.0, 66.0)  # across both edges: inconclusive, not excluded
    assert 30.0 in discussion.pe_matches(rows, bands)["not_excluded"]["tau_b"]


def test_questions_list_choices_whose_effect_exceeds_the_tolerance_and_is_significant():
    claims = {"S_tau_pe13": {"description": "<tau>", "tol": 8.0, "unit": "s"}}
    rows = [
        {"choice": "sampling interval (s)", "label": "5", "number": "tau13", "effect": 9.5, "z": 20.0},
        {"choice": "corner radius d_c (mm)", "label": "2", "number": "tau13", "effect": -4.0, "z": -25.0},
        {"choice": "time step dt (s)", "label": "1", "number": "tau13", "effect": 9.0, "z": 2.0},  # not significant
        {"choice": "protocol", "label": "x", "number": "tau13", "effect": 30.0, "z": 40.0},  # not one choice
    ]
    q = discussion.questions({"rows": rows}, claims, sensitivity.NUMBERS)
    assert [x["choice"] for x in q] == ["sampling interval (s)"]
    assert q[0]["claims"][0]["effect"] == 9.5 and q[0]["claims"][0]["tolerance"] == 8.0


def test_the_article_markdown_becomes_typst_with_its_markup_escaped(tmp_path):
    md = ("# Title\n\n*An emphasis\nover two lines.*\n\n"
          "A *word*, **bold**, `code_x`(y) [z], <τ> = 9.7 [9.4, 10] s, 50 % #x $y @z.\n\n"
          "| a | b |\n|---|---|\n| 1 | x_y |\n\n- item\n\n```\nsnakemake --cores 2\n```\n")
    t = typeset.to_typst(md)
    assert "= Title" in t and "#emph[word];" in t and "#strong[bold];" in t and '#raw("code_x");' in t
    assert r"\<τ\> \= 9.7 \[9.4, 10\] s, 50 % \#x \$y \@z." in t
    assert "#emph[An emphasis over two lines.];" in t
    assert "table.header([a], [b])" in t and r"[x\_y]" in t
    pdf = tmp_path / "a.pdf"
    typeset.compile_pdf(md, pdf, tmp_path, "")
    assert pdf.read_bytes()[:5] == b"%PDF-" and not (tmp_path / "a.pdf.part").exists()
