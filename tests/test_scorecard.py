"""The verdict rules themselves, on synthetic metrics (so the tolerance tests can fail)."""
from replicate import scorecard as sc


def m(value, lo=None, hi=None):
    return {
        "value": value,
        "ci_low": value if lo is None else lo,
        "ci_high": value if hi is None else hi,
        "n": 10,
        "se": 0.1,
        "unit": "s",
        "method": "x",
    }


CLAIM = {
    "id": "X",
    "description": "x",
    "target": "t",
    "metric": "a",
    "compare": "value",
    "paper": 37.0,
    "tolerance": 8.0,
    "unit": "s",
}


def _v(claim, metrics):
    return sc.evaluate(claim, {"t": {"metrics": metrics}})["verdict"]


def test_value_rule_is_an_equivalence_test_on_the_ci():
    """Issue 35: inside the band 37 +- 8 = [29, 45] -> reproduced; wholly outside -> not; straddling
    an edge -> inconclusive, whatever the point; the band's edges themselves count as inside."""
    assert _v(CLAIM, {"a": m(40.0, 39.0, 41.0)}) == sc.REPRODUCED
    assert _v(CLAIM, {"a": m(9.7, 9.4, 9.9)}) == sc.NOT_REPRODUCED
    assert _v(CLAIM, {"a": m(46.0, 45.5, 46.5)}) == sc.NOT_REPRODUCED
    assert _v(CLAIM, {"a": m(44.9, 44.0, 45.2)}) == sc.INCONCLUSIVE  # the point inside, the CI across 45
    assert _v(CLAIM, {"a": m(45.1, 44.8, 45.9)}) == sc.INCONCLUSIVE  # the point outside, the CI across 45
    assert _v(CLAIM, {"a": m(28.9, 28.0, 29.5)}) == sc.INCONCLUSIVE  # the lower edge
    assert _v(CLAIM, {"a": m(37.0, 29.0, 45.0)}) == sc.REPRODUCED  # edges inclusive
    assert _v(CLAIM, {"a": m(20.0, 10.0, 60.0)}) == sc.INCONCLUSIVE  # wider than the band
    assert _v(CLAIM, {"a": m(None)}) == sc.NOT_COMPARABLE
    assert _v(CLAIM, {}) == sc.NOT_COMPARABLE
    no_ci = dict(m(40.0), ci_low=None, ci_high=None, se=None)
    assert _v(CLAIM, {"a": no_ci}) == sc.INCONCLUSIVE  # a point alone decides nothing


def test_interval_verdict_at_the_edges():
    inf = float("inf")
    assert sc.interval_verdict(1.0, 2.0, 1.0, 2.0) == sc.REPRODUCED
    assert sc.interval_verdict(0.5, 1.0, 1.0, 2.0) == sc.INCONCLUSIVE  # touches the edge from outside
    assert sc.interval_verdict(0.5, 0.999, 1.0, 2.0) == sc.NOT_REPRODUCED
    assert sc.interval_verdict(-5.0, -1.0, -inf, 0.0) == sc.REPRODUCED
    assert sc.interval_verdict(-1.0, 1.0, -inf, 0.0) == sc.INCONCLUSIVE
    assert sc.interval_verdict(0.1, inf, -inf, 0.0) == sc.NOT_REPRODUCED


def test_ordering_rules_use_the_ci():
    below = dict(CLAIM, compare="below", reference=1.0)
    assert _v(below, {"a": m(0.9, 0.85, 0.95)}) == sc.REPRODUCED
    assert _v(below, {"a": m(0.9, 0.8, 1.05)}) == sc.INCONCLUSIVE
    assert _v(below, {"a": m(1.2, 1.1, 1.3)}) == sc.NOT_REPRODUCED


def test_comparisons_of_two_metrics_use_the_ci_of_the_difference():
    """Both sides' errors count: a difference of 4 with se 0.1 each is decided; the same difference
    with se 3 each (se of the difference 4.2) is not."""
    above = dict(CLAIM, compare="above", reference=None, reference_metric="b")
    assert _v(above, {"a": m(5, 4, 6), "b": m(1)}) == sc.REPRODUCED
    wide = dict(m(5, 0, 10), se=3.0)
    assert _v(above, {"a": wide, "b": dict(m(1), se=3.0)}) == sc.INCONCLUSIVE
    below = dict(CLAIM, compare="below", reference=None, reference_metric="b")
    r = sc.evaluate(below, {"t": {"metrics": {"a": dict(m(0.5047), se=0.003), "b": dict(m(0.5), se=0.003)}}})
    assert r["verdict"] == sc.INCONCLUSIVE and abs(r["cmp_value"] - 0.0047) < 1e-12
    assert abs((r["cmp_high"] - r["cmp_low"]) / 2 - sc.Z95 * (2 * 0.003**2) ** 0.5) < 1e-12
    same = dict(CLAIM, compare="same", reference=None, reference_metric="b", tolerance_rel=0.1)
    assert _v(same, {"a": m(10.2), "b": m(10.0)}) == sc.REPRODUCED  # diff 0.2 +- 0.28 inside +- 1
    assert _v(same, {"a": m(7.0), "b": m(10.0)}) == sc.NOT_REPRODUCED
    assert _v(same, {"a": m(10.9), "b": m(10.0)}) == sc.INCONCLUSIVE  # diff 0.9 +- 0.28 across 1
    assert _v(same, {"a": dict(m(10.2), se=None), "b": m(10.0)}) == sc.INCONCLUSIVE


def test_every_angle_claim_and_its_mirror_image_get_the_same_verdict():
    """Issue 35: psi -> pi/2 - psi maps an angle claim onto its mirror image; with an absolute
    tolerance (kind: angle) the verdict cannot change, wherever our CI lies.  A relative tolerance
    would fail here (0.18 +- 0.018 against 1.39 +- 0.139)."""
    import math

    claims = [c for c in sc.load_claims()["claims"] if c["kind"] == "angle" and c["compare"] == "value"]
    assert {c["id"] for c in claims} >= {"S_short_mu1", "S_short_mu2", "S_psic_mean_dl0", "S_long_mean"}
    for c in claims:
        # offsets chosen so that no CI bound falls on a band edge (where rounding decides)
        for centre in (c["paper"] + k * c["tolerance"] for k in (-2.3, -1.1, 0.0, 0.9, 3.1)):
            for half in (0.001, 0.37 * c["tolerance"], 2.05 * c["tolerance"]):
                metric = dict(m(centre, centre - half, centre + half), unit="rad")
                mc, mm = sc.mirrored(c, metric)
                assert _v(dict(c, target="t"), {c["metric"]: metric}) == _v(dict(mc, target="t"), {c["metric"]: mm}), (
                    c["id"], centre, half)
    # the rule that the test guards: a relative tolerance is refused for an angle
    bad = dict(claims[0], tolerance_reason="rel10")
    assert bad["kind"] == "angle" and math.isfinite(bad["paper"])


def test_claims_file_is_complete():
    doc = sc.load_claims()
    for c in doc["claims"]:
        assert c["expected"] in sc.VERDICTS, c["id"]
        assert c["class"] in sc.CLASSES and c["kind"] in sc.KINDS, c["id"]
        if c["compare"] == "value":
            assert c["tolerance"] > 0 and c["tolerance_reason"], c["id"]
        if c["kind"] == "angle":
            assert not c.get("tolerance_rel") and not str(c.get("tolerance_reason", "")).startswith("rel10"), c["id"]
        assert c["where"] and c["target"] and c["metric"], c["id"]
    twins = {c["id"]: c["twin_of"] for c in doc["claims"] if c.get("twin_of")}
    assert twins == {"S_short_mu2": "S_short_mu1", "S_short_sd2": "S_short_sd1"}


def test_the_claims_file_refuses_a_relative_tolerance_on_an_angle(tmp_path):
    import pytest
    import yaml

    from replicate import paper

    doc = yaml.safe_load(paper.PAPER_VALUES.read_text())
    c = next(c for c in doc["claims"] if c["id"] == "S_short_mu1")
    c["tolerance_reason"] = "rel10"
    f = tmp_path / "pv.yaml"
    f.write_text(yaml.safe_dump(doc))
    with pytest.raises(ValueError, match="S_short_mu1: an angle takes an absolute tolerance"):
        paper.load(f)
    c["tolerance_reason"], c["class"] = "x", "model_check"
    f.write_text(yaml.safe_dump(doc))
    with pytest.raises(ValueError, match="needs class_why"):
        paper.load(f)


def test_the_headline_counts_simulation_results_and_twins_once():
    rows = []
    for id_, cls, twin, verdict in (("A", "simulation", "", sc.REPRODUCED), ("A2", "simulation", "A", sc.REPRODUCED),
                                    ("B", "simulation", "", sc.NOT_REPRODUCED),
                                    ("C", "simulation", "", sc.INCONCLUSIVE),
                                    ("C2", "simulation", "C", sc.REPRODUCED),
                                    ("K", "model_check", "", sc.REPRODUCED),
                                    ("S", "symmetry_check", "", sc.REPRODUCED)):
        rows.append({"id": id_, "class": cls, "twin_of": twin, "verdict": verdict, "compared": "ours", "paper": "1.0"})
    h = sc.headline(rows)
    assert h["simulation"] == {sc.REPRODUCED: 1, sc.INCONCLUSIVE: 1, sc.NOT_REPRODUCED: 1, sc.NOT_COMPARABLE: 0}
    assert h["model_check"][sc.REPRODUCED] == 1 and h["symmetry_check"][sc.REPRODUCED] == 1
    line = sc.headline_line(rows)
    assert ("**1 of 3 with a number reproduced** (1 a value within its band), **1 inconclusive**, "
            "**1 not reproduced**") in line
    assert "model checks: 1 of 1 reproduced; symmetry checks: 1 of 1 reproduced" in line


def test_an_inconclusive_row_says_what_would_decide_it():
    r = sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(44.0, 43.0, 46.0)}}})
    assert r["verdict"] == sc.INCONCLUSIVE
    # ours 1 s inside the upper edge 45, the CI's upper half 2 s: (2/1)^2 = 4 times the data
    assert r["decide"].startswith("straddles the band's upper edge 45; ours lies 1 inside it, so about 4 times")
    assert "make it reproduced" in r["decide"]
    out = sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(46.0, 44.0, 47.0)}}})
    assert "outside it" in out["decide"] and "make it not reproduced" in out["decide"]


def test_z_distance_combines_tolerance_and_se():
    r = sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(9.7)}}})
    assert r["verdict"] == sc.NOT_REPRODUCED
    assert abs(r["z"] - (9.7 - 37.0) / (8.0**2 + 0.1**2) ** 0.5) < 1e-12


def test_a_verdict_that_flips_with_the_method_is_marked():
    claim = dict(CLAIM, alternatives=["a_lsq", "a_other"])
    rows = sc.scorecard({"claims": [claim]}, {"t": {"metrics": {"a": m(40.0), "a_lsq": m(50.0), "a_other": m(36.0)}}})
    assert rows[0]["verdict"] == sc.REPRODUCED
    assert (
        rows[0]["method_check"].startswith("METHOD-DEPENDENT: a_lsq = 50: not reproduced")
        and "a_other = 36: reproduced" in rows[0]["method_check"]
    )
    rows = sc.scorecard({"claims": [claim]}, {"t": {"metrics": {"a": m(40.0), "a_lsq": m(39.0), "a_other": m(36.0)}}})
    assert rows[0]["method_check"].startswith("same verdict with")


def test_the_scorecard_explains_itself():
    """Issue 25, item 2: the verdict rule at the top, codes spelled out, units on our values, and one
    line per claim not reproduced saying which way it misses and by how much."""
    claims = [
        dict(CLAIM, id="MISS", tolerance_reason="rel10"),
        dict(CLAIM, id="HIT", tolerance_reason="the paper's +- 8 s"),
        dict(CLAIM, id="ORDER", compare="below", reference=1.0, paper=None),
    ]
    metrics = {"t": {"metrics": {"a": m(9.7)}}}
    rows = [sc.evaluate(c, metrics) for c in claims[:2]]
    rows.append(sc.evaluate(claims[2], {"t": {"metrics": {"a": m(0.9, 0.8, 1.05)}}}))
    for r in rows:
        r["method_check"] = ""
    md = sc.to_markdown(rows)
    assert md.index("**Verdict rule.**") < md.index("| id |")
    assert "rel10" not in md.split("**Verdict rule.**")[1].split("\n", 1)[1]  # spelled out below the rule
    assert "10 % of the paper's value" in md and "| 9.7 s |" in md
    assert ("- **MISS**: ours 9.7 s, 95 % CI [9.7, 9.7] s, against the band [29, 45] s: wholly below it; ours is "
            "27.3 s below the paper's 37 s, 19.3 s beyond the tolerance of +- 8 s.") in md
    assert ("- **ORDER**: ours 0.9 s, 95 % CI [0.8, 1.05] s, against the band below 1 s: straddles the band's upper "
            "edge 1; ours lies 0.1 inside it, so about 2.3 times the data would make it reproduced") in md
    assert ("**Not reproduced** (2 claims, each in one line; the headline counts 2 simulation results "
            "not reproduced") in md
    assert "**Inconclusive** (1 claim, each in one line" in md  # MISS and HIT; ORDER


def test_a_protocol_column_says_how_many_claims_it_evaluates():
    rows = [sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(40.0)}}})]
    rows[0].update({"method_check": "", "value[p]": None, "verdict[p]": sc.NOT_COMPARABLE})
    md = sc.to_markdown(rows, protocols=["p"])
    assert "protocol `p` (the sensitivity study's runs): evaluates 0 of 1 claims" in md


def test_a_claim_whose_runs_leave_the_papers_conditions_is_not_comparable():
    """Issue 38: a 60 mm square (or another Pe or D_l) is not the paper's run: no verdict, and the
    reason names what differs; the paper's conditions give the verdict as before."""
    doc = {"claims": [CLAIM], "conditions": {"t": {"rigid": {"shape": "square", "size_mm": 40.0, "Pe": 13.0},
                                                   "fluct": {"D_l": 3.6}}}}
    ours = {"shape": "square", "size_mm": 40.0, "Pe": 13.0, "D_l": 0.0}
    runs = {"rigid": [ours], "fluct": [dict(ours, D_l=3.6)]}
    metrics = {"t": {"metrics": {"a": m(40.0, 39.0, 41.0)}, "conditions": runs}}
    assert sc.scorecard(doc, metrics)[0]["verdict"] == sc.REPRODUCED
    for role, key, value in (("rigid", "size_mm", 60.0), ("rigid", "Pe", 30.0), ("fluct", "D_l", 1.0),
                             ("rigid", "shape", "circle")):
        bad = {r: [dict(c, **({key: value} if r == role else {})) for c in cs] for r, cs in runs.items()}
        row = sc.scorecard(doc, {"t": dict(metrics["t"], conditions=bad)})[0]
        assert row["verdict"] == sc.NOT_COMPARABLE and key in row["why"] and str(value) in row["why"], (key, row["why"])
    # metrics without conditions (a sensitivity point) are evaluated as before
    assert sc.scorecard(doc, {"t": {"metrics": metrics["t"]["metrics"]}})[0]["verdict"] == sc.REPRODUCED


def test_the_papers_conditions_name_known_keys_and_match_the_default_runs():
    from replicate import paper

    doc = paper.load()
    assert doc["conditions"]["fig9"]["fluct"]["D_l"] == 3.6
    for tgt, roles in doc["conditions"].items():
        for cond in roles.values():
            assert set(cond) <= set(paper.CONDITION_KEYS), tgt


def test_an_unknown_condition_is_refused(tmp_path):
    import pytest

    from replicate import paper

    f = tmp_path / "p.yaml"
    f.write_text("claims: []\nconditions: {fig9: {rigid: {side_mm: 40}}}\n")
    with pytest.raises(ValueError, match="conditions.fig9.rigid: unknown keys"):
        paper.load(f)


def test_the_index_links_a_scenario_page_only_where_it_was_built(tmp_path):
    """A scorecard-only build of a scenario (the family scenarios) is linked by its scorecard, not
    by a reports page it does not have."""
    from replicate import reports

    for name, pages in (("with_pages", True), ("scorecard_only", False)):
        d = tmp_path / name
        d.mkdir()
        (d / "scorecard.md").write_text("Simulation results x\n")
        if pages:
            (d / "reports").mkdir()
            (d / "reports" / "index.html").write_text("")
    html = "".join(reports._scenarios_html(tmp_path))
    assert "'../scenarios/with_pages/reports/index.html'" in html
    assert "'../scenarios/scorecard_only/scorecard.md'" in html and "scorecard_only/reports" not in html


def test_form_says_what_a_comparison_tests():
    """Issue 49: a value within a band, an equality of two of ours, an ordering, a bound, a sign, no number."""
    cases = ((dict(compared="ours", paper="37.0"), "a value within its band"),
             (dict(compared="a - b", paper="same b (9.7)"), "an equality of two of ours"),
             (dict(compared="a - b", paper="above b (1.3)"), "an ordering"),
             (dict(compared="ours", paper="below 1.186", ref="1.186"), "a bound"),
             (dict(compared="ours", paper="below 0", ref="0.0"), "a sign"),
             (dict(compared="", paper=""), "no number"))
    for row, form in cases:
        assert sc.form(row) == form, (row, form)
    rows = [dict(id="A", **{"class": "simulation"}, twin_of="", verdict=sc.REPRODUCED, compared="ours", paper="below 0",
                 ref="0"),
            dict(id="B", **{"class": "model_check"}, twin_of="", verdict=sc.REPRODUCED, compared="ours", paper="1.0")]
    assert sc.reproduced_forms(rows) == {"a sign": 1}  # a check is not a simulation result
