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


def test_value_rule():
    assert sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(40.0)}}})["verdict"] == sc.REPRODUCED
    assert sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(9.7)}}})["verdict"] == sc.NOT_REPRODUCED
    assert sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(None)}}})["verdict"] == sc.NOT_COMPARABLE
    assert sc.evaluate(CLAIM, {"t": {"metrics": {}}})["verdict"] == sc.NOT_COMPARABLE


def test_ordering_rules_use_the_ci():
    below = dict(CLAIM, compare="below", reference=1.0)
    assert sc.evaluate(below, {"t": {"metrics": {"a": m(0.9, 0.85, 0.95)}}})["verdict"] == sc.REPRODUCED
    assert sc.evaluate(below, {"t": {"metrics": {"a": m(0.9, 0.8, 1.05)}}})["verdict"] == sc.NOT_REPRODUCED
    above = dict(CLAIM, compare="above", reference=None, reference_metric="b")
    assert sc.evaluate(above, {"t": {"metrics": {"a": m(5, 4, 6), "b": m(1)}}})["verdict"] == sc.REPRODUCED
    same = dict(CLAIM, compare="same", reference=None, reference_metric="b", tolerance_rel=0.1)
    assert sc.evaluate(same, {"t": {"metrics": {"a": m(10.5), "b": m(10.0)}}})["verdict"] == sc.REPRODUCED
    assert sc.evaluate(same, {"t": {"metrics": {"a": m(7.0), "b": m(10.0)}}})["verdict"] == sc.NOT_REPRODUCED


def test_claims_file_is_complete():
    doc = sc.load_claims()
    for c in doc["claims"]:
        assert c["expected"] in (sc.REPRODUCED, sc.NOT_REPRODUCED, sc.NOT_COMPARABLE), c["id"]
        if c["compare"] == "value":
            assert c["tolerance"] > 0 and c["tolerance_reason"], c["id"]
        assert c["where"] and c["target"] and c["metric"], c["id"]


def test_z_distance_combines_tolerance_and_se():
    r = sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(9.7)}}})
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
    assert "- **MISS**: ours 9.7 s is 27.3 s below the paper's 37 s, 19.3 s beyond the tolerance of +- 8 s." in md
    assert "- **ORDER**: the paper says it lies below 1; our 95 % CI [0.8, 1.05] s does not." in md
    assert "**Not reproduced** (3)" in md  # MISS and HIT (9.7 against 37 +- 8) and ORDER


def test_a_protocol_column_says_how_many_claims_it_evaluates():
    rows = [sc.evaluate(CLAIM, {"t": {"metrics": {"a": m(40.0)}}})]
    rows[0].update({"method_check": "", "value[p]": None, "verdict[p]": sc.NOT_COMPARABLE})
    md = sc.to_markdown(rows, protocols=["p"])
    assert "protocol `p` (the sensitivity study's runs): evaluates 0 of 1 claims" in md
