"""The replication article (target ``article``): a ReScience-C-style text whose every number comes
from the results.

The text is a Jinja2 template (``workflow/article/article.md.j2``) rendered to Markdown and then to
HTML (python-markdown, tables extension).  Jinja2 rather than a notebook: the article is prose with
numbers slotted in, a template keeps the prose readable as prose, and a test can read the template
and refuse any numeric literal typed into it (``tests/test_article.py``).  The context (:func:`context`)
holds only what the build wrote: the scorecard's rows, every target's metrics, the config, the
discussion's tables (replicate.discussion), the readings search's record (replicate.records.record),
the cost, machine and versions (replicate.rescience), and provenance.  The same Markdown is typeset as
a PDF (replicate.typeset).
"""

from __future__ import annotations

import csv
import datetime
import json
import math
import re
from pathlib import Path

from . import discussion as disc
from . import figures, paper, provenance, rescience, scorecard, sensitivity
from .readings import summary
from .records import record

TEMPLATE = provenance.PACKAGE.parents[1] / "workflow" / "article" / "article.md.j2"
#: the questions for the authors, a page of its own built with the article (issue 49)
QUESTIONS = TEMPLATE.with_name("questions.md.j2")
#: the paper (names it in the article's header)
PAPER = {
    "authors": "S. Kapadia and A. Kudrolli",
    "title": "Dynamical Boundary Following and Corner Trapping of Undulating Worms",
    "journal": "Soft Matter",
    "doi": "10.1039/D5SM01043H",
    "arxiv": "2501.10783",
}


def num(x, digits: int = 3) -> str:
    """A number as the article prints it: ``digits`` significant digits, an integer as an integer,
    '-' where missing."""
    if x is None or x == "" or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    x = float(x)
    if x.is_integer() and abs(x) < 1e6:
        return str(int(x))
    return f"{x:.{digits}g}"


def with_ci(m: dict | None, digits: int = 3) -> str:
    """'value [low, high]' of a metric or a scorecard row ('value' alone without a CI)."""
    if not m:
        return "-"
    v, lo, hi = m.get("value"), m.get("ci_low"), m.get("ci_high")
    reached = re.search(r"not reached up to x=([\d.eE+-]+)", str(m.get("method", "")))
    if v is None and reached:  # a crossing the sweep never reaches: say so, not '-' (referee 2026-12-24)
        return f"not reached by {num(float(reached.group(1)), digits)}"
    if v is not None and lo not in (None, "") and hi in (None, "") and "inf" in str(m.get("method", "")):
        return f"{num(v, digits)} [{num(lo, digits)}, ∞)"  # an interval open above: some replicates never cross
    if lo in (None, "") or hi in (None, "") or float(lo) == float(hi):
        return num(v, digits)
    return f"{num(v, digits)} [{num(lo, digits)}, {num(hi, digits)}]"


def paper_cell(r: dict) -> str:
    """The paper's side of a claim as the article's tables print it: its number, or for a claim
    compared with a threshold or with another of our numbers the comparison itself ("below 0.1"), as
    scorecard.csv writes it; '-' only where the paper gives nothing to compare with."""
    if r.get("paper") is not None:
        return num(r["paper"])
    return r.get("paper_text") or "-"


def figure_notes(metrics: dict, split_s: float) -> dict[str, str]:
    """What a figure's caption adds to its heading, from its metrics (issue 49: fig9's P(psi_c) shape beside the
    moments its verdicts test; the alternative reading of its panel (f))."""
    m = metrics.get("fig9", {})
    need = ("psi_c_edge_share_Dl0", "psi_c_edge_share_gauss_Dl0", "psi_c_outside_share_Dl0",
            "short_entry_density_at_bisector", "tau_long_mean", "short_density_at_bisector")
    if not all(m.get(k, {}).get("value") is not None for k in need):
        return {}
    return {"fig9": (
        f"At D_l = 0, P(ψ_c) holds {with_ci(m['psi_c_edge_share_Dl0'])} of its mass within a bin of the walls' "
        f"directions, against {num(m['psi_c_edge_share_gauss_Dl0']['value'])} for its fitted Gaussian, and "
        f"{with_ci(m['psi_c_outside_share_Dl0'])} outside [0, π/2]: its sd is a Gaussian's moment, not its shape.  "
        "Panel (f) read otherwise: the short stays' entry angle at π/4 is "
        f"{with_ci(m['short_entry_density_at_bisector'])} "
        f"times a uniform law's (their ψ_c there: {with_ci(m['short_density_at_bisector'])}), and the mean of the "
        f"stays of {num(split_s)} s or more is {with_ci(m['tau_long_mean'])} s (τ_b read as that mean).")}


def _float(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


def discussion(root: Path, cfg: dict, metrics: dict, claims: dict, with_readings: bool) -> dict:
    """The discussion of the discrepancy (replicate.discussion), the readings search's record
    (replicate.records.record: live where built and fresh, else the committed one) and what a
    ReScience replication states (replicate.rescience)."""

    sens_file = root / "metrics" / "sensitivity.json"
    sens = json.load(open(sens_file)) if sens_file.is_file() else {}
    split = disc.split_by_pe(metrics.get("fig5", {}))
    bands = {}
    for key, cid in (("tau_a", "S_tau_a_dl0"), ("tau_b", "S_tau_b_dl0")):
        c = claims.get(cid) or {}
        if c.get("band_low") not in (None, "") and c.get("band_high") not in (None, ""):
            bands[key] = (float(c["band_low"]), float(c["band_high"]))
    if len(bands) == 2:
        bands["tau_ratio"] = disc.ratio_band(bands["tau_a"], bands["tau_b"])
    rec, source, refused = record.choose(cfg, root) if with_readings else (None, "", [])
    return {
        "sens_rows": disc.open_choices(sens),
        "circle_rows": disc.circle_by_sliding(sens, cfg["model"]["sliding"]),
        "split_rows": split,
        "bands": bands,
        "matches": disc.pe_matches(split, bands) if split and len(bands) == 3 else None,
        "questions": disc.questions(sens, claims, sensitivity.NUMBERS, cfg.get("choices")),
        "record": rec,
        "record_source": source,
        "record_refused": refused,
        "record_checked": record.checked_by(rec, cfg) if rec else {},
        "families": disc.family_scenarios(rec),
        "family_calibration": disc.family_calibration(rec),
        "long_exit_s": summary.LONG_EXIT_S,
        "fine_step_lr": summary.STEP_CLASSES[0][0],
        "choices": rescience.open_choices(cfg),
        "choices_declared": [c["what"] for c in cfg.get("choices", {}).values()],
        "defaults": {c["key"]: c["default"] for c in rescience.open_choices(cfg)},
        # the letter's words (workflow/article/questions.md.j2): each default as the rule in force, where in the
        # paper each claim is, what the study says of every other choice
        "plain_defaults": {c["key"]: rescience.in_force(c) for c in rescience.open_choices(cfg)},
        "where_of": {c["id"]: c.get("where", "") for c in paper.load()["claims"]},
        "status": disc.choice_status(sens, claims, sensitivity.NUMBERS, cfg.get("choices") or {}),
        "words": {"undecided": "an effect beyond the tolerance whose interval straddles it",
                  "within tolerance": "every effect within the tolerance",
                  "not decided": "no effect beyond the tolerance, some intervals too wide to exclude one",
                  "not varied": "not varied in our study"},
        "split_s": cfg["analysis"]["tau_split_s"],
        "choice_counts": {"alone": sum(1 for c in (cfg.get("choices") or {}).values() if c.get("values")),
                          "searched": sum(1 for c in (cfg.get("choices") or {}).values() if c.get("search"))},
        "high_pe": max(cfg["targets"]["fig7"]["Pe"]),
        "trajectory_min": cfg["targets"]["fig7"]["duration_s"] / 60.0,
        "cost": rescience.cost(root),
        "machine": rescience.machine(),
        "versions": rescience.versions(),
        "seed": cfg.get("seed"),
        "z_significant": sensitivity.Z_SIGNIFICANT,
    }


def context(root, cfg: dict, targets: list[str], with_readings: bool = False) -> dict:
    """Everything the template may print, read from ``root`` (results/ or a scenario's folder)."""
    root = Path(root)
    rows = list(csv.DictReader(open(root / "scorecard.csv")))
    claims = {}
    for r in rows:
        claims[r["id"]] = dict(r, paper_text=r["paper"],
                               **{k: _float(r[k]) for k in ("paper", "value", "ci_low", "ci_high", "z")})
    headline = scorecard.headline(rows)  # simulation results only, twins once; the checks apart
    metrics = {
        t: json.load(open(root / "metrics" / f"{t}.json"))["metrics"]
        for t in targets
        if (root / "metrics" / f"{t}.json").is_file()
    }
    # the commits the metrics were made at (a job kept from an earlier build keeps its own): the byline says so
    made_at = sorted({json.load(open(root / "metrics" / f"{t}.json")).get("git_commit", "unknown")[:7]
                      + ("-dirty" if json.load(open(root / "metrics" / f"{t}.json")).get("git_commit", "")
                         .endswith("-dirty") else "")
                      for t in targets if (root / "metrics" / f"{t}.json").is_file()})
    by_target = {t: [] for t in targets}  # in the registry's order
    for r in rows:
        by_target.setdefault(r["target"], []).append(claims[r["id"]])
    by_target = {t: v for t, v in by_target.items() if v}
    corner = []
    widths = []
    for k, m in metrics.get("corner_angle", {}).items():
        match = re.fullmatch(r"mean_tau_(a|apex)([\d.]+)_Pe([\d.]+)", k)
        if match:
            corner.append({"family": match.group(1), "alpha": float(match.group(2)), "Pe": float(match.group(3)),
                           "tau": m})
        match = re.fullmatch(r"transition_width_Pe([\d.]+)", k)
        if match and m.get("value") is not None:
            widths.append({"Pe": float(match.group(1)), "width": m})
    pes = sorted({c["Pe"] for c in corner})
    hexagons = [c["alpha"] for c in corner if c["family"] == "apex"]
    corner_rows = [
        {
            "alpha": a,
            "hexagon": fam == "apex",
            "by_pe": {
                pe: next((c["tau"] for c in corner if (c["family"], c["alpha"], c["Pe"]) == (fam, a, pe)), None)
                for pe in pes
            },
        }
        for a, fam in sorted({(c["alpha"], c["family"]) for c in corner})
    ]
    for r in claims.values():
        for k in ("band_low", "band_high", "tol"):
            r[k] = _float(r.get(k))
    disc_ctx = discussion(root, cfg, metrics, claims, with_readings)
    return {
        **disc_ctx,
        # the finding in a few sentences, each chosen by a rule from this build and the record (issue 49)
        "abstract": disc.abstract(headline, claims, cfg["model"], disc_ctx["family_calibration"],
                                  disc_ctx["families"], disc_ctx["questions"], disc_ctx["record"],
                                  scorecard.reproduced_forms(rows)),
        "forms": scorecard.reproduced_forms(rows),
        "paper": PAPER,
        "claims": claims,
        "corner_pes": pes,
        "corner_rows": corner_rows,
        "corner_widths": sorted(widths, key=lambda w: w["Pe"]),
        "hexagon_range": [min(hexagons), max(hexagons)] if hexagons else None,
        "headline": headline,
        "metrics": metrics,
        "by_target": by_target,
        "headings": {t: figures.heading(t) for t in by_target if t in figures.REGISTRY},
        "notes": figure_notes(metrics, cfg["analysis"]["tau_split_s"]),
        "model": cfg["model"],
        "analysis": cfg["analysis"],
        "commit": provenance.git_commit(),
        "made_at": made_at,
        "made_dirty": any(c.endswith("-dirty") for c in made_at),
        "date": datetime.date.today().isoformat(),
    }


def render(ctx: dict, template: Path = TEMPLATE) -> str:
    """The article as Markdown."""
    import jinja2

    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(template.parent)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )
    env.filters.update(num=num, ci=with_ci, paper=paper_cell)
    return env.get_template(template.name).render(**ctx)


def escape_tags(md_text: str) -> str:
    """Every ``<`` outside code spans written as ``&lt;``: the article has no HTML of its own, and a
    claim's "<tau>" would otherwise reach the page as an unknown tag, its text lost."""
    parts = re.split(r"(`[^`]*`)", md_text)
    return "".join(s if s.startswith("`") else s.replace("<", "&lt;") for s in parts)


#: the links and image sources an HTML page keeps: http(s), mailto and relative ones (issue 51: a Markdown link
#: to javascript: stayed live); a scheme is what comes before a ':' that precedes any '/', '?' or '#'
_SAFE_SCHEMES = ("http", "https", "mailto")


def _safe_url(url: str) -> bool:
    import html as _html

    u = _html.unescape(url).strip()
    m = re.match(r"^([A-Za-z][A-Za-z0-9+.-]*):", u)
    if m is None or re.search(r"[/?#]", u[: m.end()]):
        return not re.match(r"^\s*[A-Za-z][A-Za-z0-9+.-]*\s*:", "".join(u.split()))  # no hidden scheme
    return m.group(1).lower() in _SAFE_SCHEMES


def safe_links(page: str) -> str:
    """``page`` with every href or src that is not http(s), mailto or relative replaced by '#'."""
    return re.sub(r'\b(href|src)="([^"]*)"', lambda m: m.group(0) if _safe_url(m.group(2)) else f'{m.group(1)}="#"',
                  page)


def html_page(md_text: str, title: str = "the replication article") -> str:
    """The Markdown article (or another page of it: ``title``) as a standalone HTML page with a link back to
    the index."""
    import markdown

    body = safe_links(markdown.markdown(escape_tags(md_text), extensions=["tables", "toc"]))
    style = (
        "body{font-family:serif;max-width:900px;margin:auto;padding:1em;line-height:1.45}"
        "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px}"
        "img{max-width:100%}"
    )
    return (
        f"<!doctype html><html lang='en'><head><meta charset='utf-8'><title>replicate: {title}</title>"
        f"<style>{style}</style></head><body>"
        "<p><a href='index.html'>← index: every report, figure and the scorecard</a></p>"
        f"{body}</body></html>\n"
    )
