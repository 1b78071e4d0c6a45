"""The replication article (issue 25, item 7): no number typed into its source, every number read
from the results, rebuilt when they change."""

import csv
import json
import re
from pathlib import Path

import yaml

from replicate import article, checker

ROOT = Path(__file__).resolve().parents[1]
CFG = checker.load(yaml.safe_load((ROOT / "config.yaml").read_text()))
#: what the article's source may spell with digits: references to the paper's figures, equations,
#: sections and movies, years, the paper's DOI and arXiv id, the CI level, D_t = D_r l_r^2/4 (an
#: equation's constant), the commands of its code blocks
ALLOWED = [
    r"```.*?```",
    r"\bEqs?\. \(\d+\)(-\(\d+\))?",
    r"\bFigs?\. \d+(\([a-z, ]+\))?",
    r"\bSec\. [IVX]+( [A-Z])?\b",
    r"\bS\d(-S\d)?\b",
    r"\b(19|20)\d\d\b",
    re.escape(article.PAPER["doi"]),
    re.escape(article.PAPER["arxiv"]),
    r"\b95 %",
    r"l_r\^2/4",
]


def _literals(text: str) -> list[str]:
    text = re.sub(r"\{#.*?#\}|\{\{.*?\}\}|\{%.*?%\}", " ", text, flags=re.S)
    for pattern in ALLOWED:
        text = re.sub(pattern, " ", text, flags=re.S)
    return re.findall(r"[^\s]*\d[^\s]*", text)


def test_the_articles_source_holds_no_numeric_literal():
    sources = sorted(article.TEMPLATE.parent.glob("*.j2"))  # the article and the parts it includes
    assert len(sources) >= 3
    found = {f.name: _literals(f.read_text()) for f in sources}
    assert not any(found.values()), found
    assert _literals("tau = 37 s, as Fig. 5 shows") == ["37"]  # (the check can fail)


def _results(tmp_path, tau13: float) -> Path:
    root = tmp_path / "results"
    (root / "metrics").mkdir(parents=True)
    cols = ["id", "description", "target", "unit", "paper", "value", "ci_low", "ci_high", "z", "verdict"]
    rows = [
        dict(zip(cols, (i, f"claim {i}", "fig5", "s", 37.0, v, v - 1, v + 1, 0.0, verdict)))
        for i, v, verdict in (
            ("S_tau_pe13", tau13, "not reproduced"),
            ("S_pe_at_37s", 60.25, "not reproduced"),
            ("S_tau_b_dl0", 11.5, "not reproduced"),
            ("K_psi_o", 1.19, "reproduced"),
            ("S_tau_a_dl0", 8.25, "not reproduced"),
            ("S_circle_mean_psi_b", 0.95, "not reproduced"),
        )
    ]
    with open(root / "scorecard.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, cols)
        w.writeheader()
        w.writerows(rows)
    (root / "metrics" / "corner_angle.json").write_text(
        json.dumps({"metrics": {"mean_tau_a90_Pe13": {"value": 12.5, "ci_low": 11.0, "ci_high": 14.0}}})
    )
    return root


def test_every_number_comes_from_the_results_and_follows_them(tmp_path):
    root = _results(tmp_path, 9.683)
    md = article.render(article.context(root, CFG, ["fig5", "corner_angle"]))
    assert "9.68 [8.68, 10.7]" in md and "60.2 [59.2, 61.2]" in md and "**1 are reproduced**" in md
    assert "12.5 [11, 14]" in md  # the corner-angle table, from corner_angle's metrics
    root2 = _results(tmp_path / "b", 12.25)
    md2 = article.render(article.context(root2, CFG, ["fig5", "corner_angle"]))
    assert "12.2 [11.2, 13.2]" in md2 and "9.68" not in md2
    html = article.html_page(md)
    assert "href='index.html'" in html and "<table>" in html and "|---|" not in html


def _record(fresh: bool) -> dict:
    from replicate.records import record

    m = {"value": 38.5, "ci_low": 36.0, "ci_high": 41.0, "se": 1.2, "n": 900}
    fam = "coarse step, every-frame sampling, any exit"
    return {
        "format": record.FORMAT,
        "stages": ["screening", "refinement"],
        "provenance": {"commit": "abc1234", "date": "2026-12-22T06:00:00+00:00",
                       "config_hash": record.config_hash(CFG) if fresh else "stale",
                       "sources_hash": record.sources_hash()},
        "search": {"cells": 128, "combinations": 5000, "screenings": [{"readings": 4000, "calibrated": 61},
                                                                      {"readings": 4000, "calibrated": 57}],
                   "stable": 40, "any": 78, "refined_evaluations": 600, "calibration_claims": ["S_tau_pe13"],
                   "heldout_claims": ["S_tau_a_dl0"], "calibrated_score": 2.0, "job_s": {"total": 4321.0,
                                                                                      "by_stage": {"screen": 4000.0}}},
        "families": [{"group": fam, "evaluated": 700, "calibrated": {"0": 33, "1": 30}, "stable": 21,
                      "heldout": {"S_tau_a_dl0": [0, 40]}, "realisation_needs": {"0": {"either": 3, "exact": 2,
                                                                                        "single_correction": 1}},
                      "representative": {"describe": "dt 2 s (the representative)", "tau_pe13": [m, m]}}],
        "heldout": [], "nothing_reproduces": ["S_tau_a_dl0"], "best_by_calibration": "dt 2 s",
        "coarse_step": {"readings": ["r1"], "dts": [1.0, 2.0], "Pe": [13.0], "bands": {}, "window": {"r1": [2.0]},
                        "metrics": {f"{q}[r1, dt=2]": m for q in ("tau13", "pe37", "tau_a", "tau_b")}},
    }


def test_the_article_reads_a_fresh_readings_record_and_refuses_a_stale_one(tmp_path, monkeypatch):
    from replicate.records import record

    root = _results(tmp_path, 9.683)
    path = tmp_path / "record.json"
    monkeypatch.setattr(record, "COMMITTED", path)
    record.write(_record(fresh=True), path)
    md = article.render(article.context(root, CFG, ["fig5"], with_readings=True))
    assert "commit `abc1234`" in md and "Screening 1: 61 of 4000" in md and "dt 2 s (the representative)" in md
    assert "S_tau_a_dl0" in md.split("What no calibrated reading reproduces")[1]
    assert "| r1 | 2 | 38.5 [36, 41]" in md  # the coarse-step window
    assert "need `exact`" in md
    screened_only = dict(_record(fresh=True), stages=["screening"], nothing_reproduces=None)
    record.write(screened_only, path)
    md = article.render(article.context(root, CFG, ["fig5"], with_readings=True))
    assert "holds the search's screening only" in md and "What no calibrated reading reproduces" not in md
    record.write(_record(fresh=False), path)
    md = article.render(article.context(root, CFG, ["fig5"], with_readings=True))
    assert "No readings record matches this checkout" in md and "configuration changed" in md


def test_no_claims_text_is_lost_between_the_markdown_and_the_html():
    """Issue 38 item 4 / issue 39 item 12: "<tau>" in a claim's description reached the page as an
    unknown tag, its text gone; in a code span it stays code."""
    md = "| claim |\n|---|\n| (<tau> with D_l = 3.6 equals <tau> with D_l = 0) |\n\nthe key `a<b>` and 1 < 2\n"
    page = article.html_page(md)
    assert page.count("&lt;tau&gt;") == 2 and "<tau>" not in page
    assert "<code>a&lt;b&gt;</code>" in page and "1 &lt; 2" in page


def test_the_article_states_the_family_scenarios_and_how_far_the_record_was_checked(tmp_path, monkeypatch):
    """Issue 37, item 3: the family scenarios' whole-build verdicts, the held-out claims none reproduces,
    and, for a record made fresh by a check, what that check reran."""
    from replicate.records import record

    root = _results(tmp_path, 9.683)
    path = tmp_path / "record.json"
    monkeypatch.setattr(record, "COMMITTED", path)
    rec = _record(fresh=True)
    rec["search"]["screen_files"] = 24
    claims = [{"id": "S_tau_pe13", "class": "simulation", "twin_of": "", "verdict": "reproduced"},
              {"id": "S_tau_a_dl0", "class": "simulation", "twin_of": "", "verdict": "not reproduced"},
              {"id": "S_psic_mean_dl0", "class": "simulation", "twin_of": "", "verdict": "reproduced"},
              {"id": "K_psi_o", "class": "model_check", "twin_of": "", "verdict": "reproduced"},
              {"id": "S_regimes", "class": "simulation", "twin_of": "", "verdict": "not comparable"}]
    rec["family_scenarios"] = {
        "provenance": {"commit": "fed4321", "config_hash": record.build_config_hash(CFG),
                       "sources_hash": record.build_sources_hash()},
        "scenarios": {"family_x": {"group": "coarse step, every-frame sampling, any exit", "describe": "dt 2 s rep",
                                   "calibration_claims": ["S_tau_pe13"], "claims": claims, "metrics_digest": {}}}}
    rec["provenance"]["sources_hash"] = "0" * 16  # the code changed since the search ...
    rec["verified"] = [record.verified_entry(rec, CFG, "cafe123" + "0" * 33, "2026-12-22T09:00:00+00:00",
                                             {"screen": ["s0-dt4"], "coarse_step": True,
                                              "family_scenarios": ["family_x"]},
                                             True)]  # ... and a check found the same numbers
    record.write(rec, path)
    md = article.render(article.context(root, CFG, ["fig5"], with_readings=True))
    assert "checked at commit `cafe123`" in md and "the screening jobs s0-dt4" in md and "other 23 screening jobs" in md
    row = next(line for line in md.splitlines() if line.startswith("| `family_x`"))
    assert "S_tau_pe13: reproduced" in row and "| 1 / 1 / 0 / 1 |" in row and "S_psic_mean_dl0" in row
    # issue 49: "none reproduces" stands beside the counts (reproduced / inconclusive / not reproduced)
    assert "S_tau_a_dl0 0 / 0 / 1; S_psic_mean_dl0 1 / 0 / 0." in md
    assert "No family scenario reproduces S_tau_a_dl0 (1 of\nthe 2;" in md
    assert "Not comparable in any (the paper gives no number):\nS_regimes." in md
    rec["verified"] = []
    record.write(rec, path)
    md = article.render(article.context(root, CFG, ["fig5"], with_readings=True))
    assert "No readings record matches this checkout" in md and "search's code changed" in md
