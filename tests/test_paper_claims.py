"""Tolerance tests: every claim of workflow/paper_values.yaml against the workflow's metrics.

One test per claim, named by its id.  A claim our replication does not reproduce is a strict xfail
whose reason states our value and 95 % CI, so a change that makes it pass is noticed; qualitative
claims must yield their metric and the verdict "not comparable".  Where the metrics are missing or
out of date, the session fixture brings the scorecard up to date with Snakemake first (reusing what
is current), so `pytest` alone is a complete check.
"""
import json
from pathlib import Path

import pytest
from conftest import build_in_checkout

from replicate import scorecard

ROOT = Path(__file__).resolve().parents[1]
CLAIMS = scorecard.load_claims()


@pytest.fixture(scope="session")
def metrics():
    r = build_in_checkout("scorecard")
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    out = {}
    for f in (ROOT / "results" / "metrics").glob("*.json"):
        m = json.loads(f.read_text())
        out[m["target"]] = m
    return out


def _ours(row):
    u = f" {row['unit']}" if row["unit"] else ""
    if row["value"] is None:
        return "no value"
    ci = (
        f" [{row['ci_low']:.4g}, {row['ci_high']:.4g}]"
        if row["ci_low"] is not None and row["ci_high"] is not None
        else ""
    )
    return f"ours {row['value']:.4g}{u}{ci} (n = {row['n']})"


@pytest.mark.parametrize("claim", CLAIMS["claims"], ids=[c["id"] for c in CLAIMS["claims"]])
def test_claim(claim, metrics, request):
    row = scorecard.evaluate(claim, metrics)
    expected = claim["expected"]
    if expected == scorecard.NOT_COMPARABLE:
        assert claim["metric"] in metrics[claim["target"]]["metrics"], "the metric must still be measured"
        assert row["verdict"] == scorecard.NOT_COMPARABLE
        return
    paper = claim.get("paper")
    if expected in (scorecard.NOT_REPRODUCED, scorecard.INCONCLUSIVE):
        # a strict xfail: the claim must keep exactly this verdict (a change to reproduced, or between
        # not reproduced and inconclusive, is noticed)
        assert row["verdict"] == expected, f"{claim['id']}: expected {expected}, got {row['verdict']}: {_ours(row)}"
        request.applymarker(
            pytest.mark.xfail(
                strict=True, reason=f"{expected}: {_ours(row)} vs paper {row['paper']} {row['tolerance']}"
            )
        )
    assert row["verdict"] == scorecard.REPRODUCED, (
        f"{claim['id']}: {_ours(row)} vs paper {paper if paper is not None else row['paper']}, tolerance "
        f"{row['tolerance']}"
    )


def test_every_metric_carries_its_uncertainty(metrics):
    """Every number has its CI, se and n; a missing bound or se must be explained in its method."""
    for t, m in metrics.items():
        assert m["seeds"] or t == "fig4d", t  # fig4d is analytic plus a noise-free run
        for name, v in m["metrics"].items():
            assert set(v) >= {"value", "ci_low", "ci_high", "se", "n", "unit", "method"}, (t, name)
            if v["value"] is None or v["method"].startswith("not comparable"):
                continue
            assert v["n"] >= 1, (t, name, v)
            if v["se"] is None or v["ci_low"] is None or v["ci_high"] is None:
                # ... or the interval rule's refusal (replicate.fits.units: fewer than 16 units)
                assert ("null" in v["method"] or "no error estimate" in v["method"]
                        or "no interval for" in v["method"]), (t, name, v)
            else:
                assert v["ci_low"] <= v["value"] <= v["ci_high"], (t, name, v)


def test_one_quantity_has_one_estimate(metrics):
    """Issue 35: <tau> at Pe = 13 in the 40 mm square, measured from the same run by fig5, fig7, fig9,
    corner_angle and the sensitivity study's default, has one value and one CI in every metrics file
    (its resampling is seeded by the stays, not by the file, with one count, analysis.stay_resamples)."""
    import math

    where = (("fig5", "mean_tau_Pe13"), ("fig7", "mean_tau_Pe13"), ("fig9", "mean_tau_Dl0"),
             ("corner_angle", "mean_tau_a90_Pe13"), ("sensitivity", "tau13[default]"))
    seen = {t: metrics[t]["metrics"][k] for t, k in where if t in metrics and k in metrics[t]["metrics"]}
    assert len(seen) >= 3, sorted(seen)
    first = next(iter(seen.values()))
    for t, v in seen.items():
        for k in ("value", "ci_low", "ci_high", "se", "n"):
            assert math.isclose(v[k], first[k], rel_tol=1e-12), (t, k, v[k], first[k])


def test_mirror_twins_get_the_same_verdict(metrics):
    """Issue 35: mu2 = pi/2 - mu1 and sd2 = sd1 in a mirror-symmetric corner; a verdict rule that
    respects the symmetry gives each pair one verdict, whatever it is."""
    rows = {c["id"]: scorecard.evaluate(c, metrics) for c in CLAIMS["claims"]}
    for c in CLAIMS["claims"]:
        if c.get("twin_of"):
            assert rows[c["id"]]["verdict"] == rows[c["twin_of"]]["verdict"], (c["id"], c["twin_of"])


def test_scorecard_lists_every_claim(metrics):
    md = (ROOT / "results" / "scorecard.md").read_text()
    for c in CLAIMS["claims"]:
        assert f"| {c['id']} |" in md


#: a printed estimate: 'value [low, high]' (the article's, README's and index's form; the scorecard's table
#: prints the three in columns of their own)
_NUMBER = r"(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?)"
_TRIPLE = rf"(?<![\w.\[]){_NUMBER} \[{_NUMBER}, {_NUMBER}\]"


def _printed_as(x: str, v: float) -> bool:
    """Whether ``v`` printed with the significant digits of ``x`` reads ``x``."""
    digits = len(x.lstrip("-").replace(".", "").lstrip("0")) or 1
    return float(x) == float(f"{v:.{digits}g}") or float(x) == round(v, max(0, len(x.partition(".")[2])))


def _estimates(text: str) -> list[tuple[str, str, str, str]]:
    """Every printed 'value [low, high]' of ``text`` with its line, the lines of a passage that says it is a
    study's own estimate (from 'the study's own' to the next heading) left out."""
    import re

    out, own = [], False
    for line in text.splitlines():
        if line.startswith("#") or line.startswith("<h"):
            own = False
        if "the study's own" in line:
            own = True
        if own:
            continue
        out += [(m.group(1), m.group(2), m.group(3), line) for m in re.finditer(_TRIPLE, line)]
    return out


def _reads_as(triple: tuple, m: dict) -> bool:
    return all(m.get(k) is not None and _printed_as(x, float(m[k])) for x, k in zip(triple, ("value", "ci_low",
                                                                                            "ci_high")))


def test_every_file_prints_one_value_and_one_ci_per_quantity():
    """Issue 49: Pe(37 s) had four values (the scorecard's, the sensitivity study's default, the D_l-only
    variants', the README's snapshot).  Every 'value [low, high]' that the article, the questions page, the
    index and the README print with a claim's value (3 significant digits or more) is that claim's value and CI,
    or an estimate of another quantity (another metric of the build, of another claim or of none); a passage
    that says it is a study's own estimate is left out.  The scorecard's table prints each claim's CI."""
    import csv
    import html

    from replicate import sensitivity

    r = build_in_checkout("results/reports/index.html", "results/reports/article.pdf")
    assert r.returncode == 0, r.stderr[-3000:]
    rows = [row for row in csv.DictReader(open(ROOT / "results" / "scorecard.csv"))
            if row["value"] and row["ci_low"] and row["ci_high"] and row["ci_low"] != row["ci_high"]]
    # every metric of the build, with the claim whose quantity it is (None: a quantity no claim names)
    claim_of = {(c["target"], c["metric"]): c["id"] for c in CLAIMS["claims"]}
    claim_of.update({("sensitivity", n[0]): n[4] for n in sensitivity.NUMBERS})
    others = []
    for f in sorted((ROOT / "results" / "metrics").glob("*.json")):
        for name, m in json.loads(f.read_text()).get("metrics", {}).items():
            if isinstance(m, dict):
                key = (f.stem, name.split("[")[0]) if f.stem == "sensitivity" else (f.stem, name)
                others.append((claim_of.get(key), m))
    files = [ROOT / "results" / "reports" / f for f in ("article.md", "questions.md", "index.html")]
    files += [ROOT / "README.md"]
    checked = 0
    for f in files:
        for x, lo, hi, line in _estimates(html.unescape(f.read_text())):
            for row in rows:
                v = float(row["value"])
                if len(x.lstrip("-").replace(".", "").lstrip("0")) < 3 or not _printed_as(x, v):
                    continue
                checked += 1
                if _reads_as((x, lo, hi), row):
                    continue
                # another quantity's estimate that happens to print the same value (<tau> at Pe 1 and mu2)
                elsewhere = [cid for cid, m in others if _reads_as((x, lo, hi), m)]
                assert elsewhere and row["id"] not in elsewhere, (f.name, row["id"], (x, lo, hi), line)
    assert checked >= 4, checked  # the abstract's <tau> and Pe(37 s), at least, in the article and the README
    md = (ROOT / "results" / "scorecard.md").read_text()
    for row in rows:
        line = next(ln for ln in md.splitlines() if ln.startswith(f"| {row['id']} |"))
        assert f"{float(row['ci_low']):.4g}" in line and f"{float(row['ci_high']):.4g}" in line, (row["id"], line)
