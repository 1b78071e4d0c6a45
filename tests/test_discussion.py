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


def test_questions_list_choices_whose_effect_exceeds_the_tolerance_decidedly():
    """A choice is a question where its effect's whole 95 % CI lies beyond the claim's tolerance, on the claim's
    own number (not another fit method's), with |z| >= Z_SIGNIFICANT and the variant's interval closed; an
    effect whose CI straddles the tolerance, or rests on an open interval, is undecided (referee 2026-12-24)."""
    claims = {"S_tau_pe13": {"description": "<tau>", "tol": 8.0, "unit": "s", "metric": "mean_tau_Pe13"},
              "S_tau_a_dl0": {"description": "tau_a", "tol": 1.5, "unit": "s", "metric": "tau_a_Dl0"}}
    rows = [
        {"choice": "sampling interval (s)", "variant": "s5", "label": "5", "number": "tau13", "effect": 9.5,
         "z": 20.0, "se": 0.5},
        {"choice": "corner radius d_c (mm)", "variant": "d2", "label": "2", "number": "tau13", "effect": -8.5,
         "z": -25.0, "se": 0.34},  # beyond, but its CI [-9.2, -7.8] straddles -8: undecided
        {"choice": "time step dt (s)", "variant": "dt1", "label": "1", "number": "tau13", "effect": 9.0, "z": 2.0,
         "se": 4.5},  # not significant
        {"choice": "protocol", "variant": "p", "label": "x", "number": "tau13", "effect": 30.0, "z": 40.0,
         "se": 0.75},  # not one choice
        {"choice": "P(tau) fit method", "variant": "ll", "label": "loglinear", "number": "tau_a_binned",
         "effect": 5.0, "z": 30.0, "se": 0.1},  # another method's number of the claim: not the claim's
        {"choice": "boundary contact rule", "variant": "open", "label": "h", "number": "tau13", "effect": 12.0,
         "z": 30.0, "se": 0.4},  # the variant's own interval is open
    ]
    pts = {"open": {"numbers": {"tau13": {"value": 21.7, "ci_low": 20.0, "ci_high": None}}}}
    q = discussion.questions({"rows": rows, "points": pts}, claims, sensitivity.NUMBERS)
    assert [x["choice"] for x in q] == ["sampling interval (s)"]
    c = q[0]["claims"][0]
    assert c["effect"] == 9.5 and c["tolerance"] == 8.0 and c["ci_low"] == pytest.approx(9.5 - 1.96 * 0.5, abs=1e-3)
    choices = {k: {"what": w} for k, w in (("a", "sampling interval (s)"), ("b", "corner radius d_c (mm)"),
                                          ("c", "realisation"), ("d", "boundary contact rule"))}
    status = discussion.choice_status({"rows": rows, "points": pts}, claims, sensitivity.NUMBERS, choices)
    assert status == {"sampling interval (s)": "moves a claim", "corner radius d_c (mm)": "undecided",
                      "realisation": "not varied", "boundary contact rule": "undecided"}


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


def _fam_record(fine_any: int):
    """A record with three families (fine/any, fine/long, coarse/any) and two family scenarios whose
    claims include a mirror pair that disagrees."""
    fams = [{"group": "fine step, coarser sampling, any exit", "calibrated": {"0": fine_any, "1": 0}, "evaluated": 9},
            {"group": "fine step, coarser sampling, long minimum exit", "calibrated": {"0": 3, "1": 2}, "evaluated": 9},
            {"group": "coarse step, every-frame sampling, any exit", "calibrated": {"0": 4, "1": 5}, "evaluated": 9}]

    def claims(v_a, v_mu1, v_mu2):
        return [{"id": "S_tau_pe13", "class": "simulation", "twin_of": "", "verdict": "reproduced"},
                {"id": "S_tau_a_dl0", "class": "simulation", "twin_of": "", "verdict": v_a,
                 "value": "16.5", "ci_low": "15.1", "ci_high": "17.9"},
                {"id": "S_short_mu1", "class": "simulation", "twin_of": "", "verdict": v_mu1},
                {"id": "S_short_mu2", "class": "simulation", "twin_of": "S_short_mu1", "verdict": v_mu2}]

    scen = {"family_a": {"group": "fine step, coarser sampling, long minimum exit", "describe": "dt 0.01 s",
                         "calibration_claims": ["S_tau_pe13"], "claims": claims("inconclusive", "reproduced",
                                                                                  "not reproduced")},
            "family_b": {"group": "coarse step, every-frame sampling, any exit", "describe": "dt 2 s",
                         "calibration_claims": ["S_tau_pe13"], "claims": claims("not reproduced", "reproduced",
                                                                                  "reproduced")}}
    return {"families": fams, "family_scenarios": {"provenance": {}, "scenarios": scen}, "stages": ["screening"]}


def test_family_counts_use_the_scorecards_twin_rule_and_none_comes_with_counts():
    fam = discussion.family_scenarios(_fam_record(0))
    rows = {r["name"]: r for r in fam["rows"]}
    # family_a's mirror pair disagrees: inconclusive, as the scorecard's headline counts it
    assert rows["family_a"]["inconclusive"] == 2 and rows["family_a"]["reproduced"] == 0
    assert rows["family_b"]["reproduced"] == 1 and rows["family_b"]["not_reproduced"] == 1
    assert fam["none"] == ["S_tau_a_dl0"]
    assert fam["tally"]["S_tau_a_dl0"] == {"reproduced": 0, "inconclusive": 1, "not reproduced": 1}
    assert fam["values"][0]["cells"]["S_tau_a_dl0"]["value"] == pytest.approx(16.5)


def test_the_abstract_states_the_fine_step_condition_only_where_the_record_supports_it():
    claims = {"S_tau_pe13": {"value": 9.69, "ci_low": 9.42, "ci_high": 9.96, "paper": 37.0, "tol": 8.0,
                             "verdict": "not reproduced"},
              "S_pe_at_37s": {"value": 60.0, "ci_low": 57.8, "ci_high": 62.0, "paper": 13.0, "tol": 1.3,
                              "verdict": "not reproduced"}}
    head = {"simulation": {"reproduced": 4, "inconclusive": 3, "not reproduced": 12, "not comparable": 4}}
    model = {"dt_s": 0.005, "v_r_mm_s": 1.74, "l_r_mm": 15.0}
    for fine_any, says in ((0, True), (2, False)):
        rec = _fam_record(fine_any)
        ab = discussion.abstract(head, claims, model, discussion.family_calibration(rec),
                                 discussion.family_scenarios(rec), [], rec)
        assert len(ab) <= 8
        assert ("never with any exit" in " ".join(ab)) is says, ab
    text = " ".join(ab)
    assert "9.69 [9.42, 9.96] s" in text and "3.8 times shorter" in text and "Pe 60 [57.8, 62]" in text
    assert "reproduces 4, 3 are inconclusive and 12 are not reproduced" in text
    assert "No family scenario reproduces S_tau_a_dl0 (1 inconclusive, 1 not reproduced)" in text
    assert "refinement" in text  # the record holds the screenings only


def test_the_choices_table_shows_the_stay_rule_in_force():
    """Issue 49: under the default stay rule (any exit ends a stay) the minimum exit is not in force, and the
    row says which rule is, read from the resolved config."""
    import yaml

    from replicate import checker, rescience

    cfg = checker.load(yaml.safe_load((rescience.CONFIG).read_text()))
    row = next(c for c in rescience.open_choices(cfg) if c["key"] == "analysis.min_exit_s")
    rule = cfg["analysis"]["stay_end_rule"]
    if rule == "min_exit":
        assert "not in force" not in str(row["default"])
    else:
        assert f"not in force: analysis.stay_end_rule = {rule}" in str(row["default"]) and rule in row["why"]
    cfg["analysis"]["stay_end_rule"] = "min_exit"
    row = next(c for c in rescience.open_choices(cfg) if c["key"] == "analysis.min_exit_s")
    assert "not in force" not in str(row["default"])


def test_inline_markup_spans_code_and_a_code_span_cannot_run_typst():
    """Issue 49: the byline's emphasis holds a code span (the commit) and showed literal asterisks; issue 51: a
    code span ending a Typst string with a backslash ran what followed as Typst."""
    t = typeset.inline("*Built from commit `abc`; every number below.*")
    assert t == '#emph[Built from commit #raw("abc");; every number below.];' and "\\*" not in t
    evil = typeset.inline('`x\\")#read("/etc/passwd")` and `C:\\path\\`')
    assert evil == '#raw("x\\\\\\")#read(\\"/etc/passwd\\")"); and #raw("C:\\\\path\\\\");'
    assert typeset.inline("a * b * c") == r"a \* b \* c"  # an unmatched or spaced marker is text


def test_the_article_pdf_keeps_its_main_part_within_twelve_pages_and_its_byline_clean():
    """Issue 49: at most MAX_MAIN_PAGES pages before the appendix, and no literal asterisk in the byline (read
    from this checkout's build; the article target builds it)."""
    from conftest import ROOT, build_in_checkout

    r = build_in_checkout("results/reports/article.pdf")
    assert r.returncode == 0, r.stderr[-3000:]
    typ = ROOT / "results" / "reports" / "article.typ"
    pages = typeset.main_pages(typ, ROOT / "results")
    assert pages is not None and pages <= typeset.MAX_MAIN_PAGES, pages
    head = typ.read_text().split("== Abstract")[0]
    assert "#emph[A replication" in head and "\\*" not in head


def test_no_reason_in_the_choices_table_is_cut_mid_sentence():
    """Issue 49: a comment continued on lines indented less than its '#' (but below its key) was cut, and the
    rule in force quoted a cut comment: every reason is the whole comment, its parentheses closed."""
    import yaml

    from replicate import checker, rescience

    text = rescience.CONFIG.read_text()
    cfg = checker.load(yaml.safe_load(text))
    for c in rescience.open_choices(cfg, text):
        assert c["why"].count("(") == c["why"].count(")"), (c["key"], c["why"])
        assert not c["why"].rstrip().endswith((",", "(", "|", ":")), (c["key"], c["why"])
    cfg_text = "model:\n  a: 1   # first line\n    # second line, deeper than the key\n  # the next key's\n  b: 2\n"
    assert rescience._comment("model.a", cfg_text) == "first line second line, deeper than the key"


def test_every_count_the_article_and_index_print_goes_through_the_scorecards_twin_rule(monkeypatch):
    """Issue 49: one twin rule.  With scorecard.counted made to call every claim inconclusive, every count the
    article (headline, abstract, family scenarios), the questions page and the index's headline print follows:
    none of them counts verdicts on its own."""
    import csv

    import yaml
    from conftest import ROOT, build_in_checkout

    from replicate import article, checker, figures, scorecard
    from replicate.records import record

    r = build_in_checkout("results/reports/article.pdf")
    assert r.returncode == 0, r.stderr[-3000:]
    real = scorecard.counted

    def everything_inconclusive(rows, column="verdict"):
        return {i: (cls, scorecard.INCONCLUSIVE) for i, (cls, _) in real(rows, column).items()}

    monkeypatch.setattr(scorecard, "counted", everything_inconclusive)
    monkeypatch.setattr(record, "stale_reasons", lambda rec, cfg: [])  # the committed record, whatever its age
    cfg = checker.load(yaml.safe_load((ROOT / "config.yaml").read_text()))
    ctx = article.context(ROOT / "results", cfg, list(figures.REGISTRY), with_readings=True)
    md = article.render(ctx)
    sim = ctx["headline"]["simulation"]
    assert sim["reproduced"] == 0 and sim["not reproduced"] == 0 and not ctx["forms"]
    assert "**0 are reproduced**" in md and "this default reproduces 0," in " ".join(ctx["abstract"])
    if ctx["families"]:
        assert all(row["reproduced"] == 0 and row["not_reproduced"] == 0 for row in ctx["families"]["rows"])
    rows = list(csv.DictReader(open(ROOT / "results" / "scorecard.csv")))
    assert "**0 of" in scorecard.headline_line(rows)


def test_no_string_reaching_the_pdf_runs_typst_and_a_trailing_backslash_compiles(tmp_path):
    """Issue 51: hostile strings in every kind of field the article's Markdown has (a heading, a paragraph, a
    table cell, a list item, a code span, a code block, an image's caption and path): the PDF compiles, and the
    labelled metadata an escaped call would have placed is not in it; a Windows path ending in a backslash
    compiles."""
    import json

    import typst

    evil = '#metadata("PWNED") <pwned>'
    quoted = '\\")' + evil + '#raw("'
    md = (f"# {evil}\n\nA paragraph {evil} and `{quoted}` and `C:\\results\\`.\n\n"
          f"| a | b |\n|---|---|\n| {evil} | `{quoted}` |\n\n- {evil}\n\n"
          f"```\n{quoted}\n```\n\n```\nx ```\n{evil}\n```\n\n![{evil}](img\\{evil}.png)\n")
    t = typeset.to_typst(md.replace("![", "!\\["))  # the image line as text (no such image to compile)
    pdf = tmp_path / "a.pdf"
    (tmp_path / "a.typ").write_text(t)
    typst.compile(str(tmp_path / "a.typ"), output=str(pdf), root=str(tmp_path))
    assert json.loads(typst.query(str(tmp_path / "a.typ"), "<pwned>", root=str(tmp_path))) == []
    img = typeset.to_typst('![x](dir\\"+x+".png)\n')  # a path with a backslash and quotes
    assert 'image("dir\\\\\\"+x+\\".png"' in img


def test_only_web_mail_and_relative_links_survive_into_the_html():
    from replicate import article

    page = article.html_page("[a](javascript:alert(1)) [b](https://x.org) [c](mailto:a@b.c) [d](../f.png) "
                             "[e](data:text/html,x) [f](JaVaScript:y)\n\n![g](vbscript:z)")
    assert "javascript" not in page.lower() and "vbscript" not in page and "data:" not in page
    assert 'href="https://x.org"' in page and 'href="mailto:a@b.c"' in page and 'href="../f.png"' in page
    assert page.count('href="#"') == 3 and 'src="#"' in page
