"""The paper-vs-replica scorecard: every claim of workflow/paper_values.yaml against our metrics.

Verdicts: "reproduced", "not reproduced", "not comparable" (qualitative claims,
or a metric that could not be measured, e.g. a rod that does not fit its
chamber).  The comparison rules are documented at the top of paper_values.yaml.
"""
from __future__ import annotations

import csv
import io
import math

from . import paper

REPRODUCED = "reproduced"
NOT_REPRODUCED = "not reproduced"
NOT_COMPARABLE = "not comparable"

PAPER_VALUES = paper.PAPER_VALUES


def load_claims(path=PAPER_VALUES) -> dict:
    """The claims and context of ``path`` (replicate.paper reads and checks it)."""
    return paper.load(path)


def _num(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def evaluate(claim: dict, metrics: dict) -> dict:
    """One scorecard row for ``claim`` given ``metrics`` = {target: metrics JSON}."""
    tgt = metrics.get(claim["target"], {}).get("metrics", {})
    m = tgt.get(claim["metric"])
    row = {
        "id": claim["id"],
        "description": claim["description"],
        "target": claim["target"],
        "metric": claim["metric"],
        "unit": claim.get("unit", ""),
        "paper": claim.get("paper"),
        "value": None,
        "ci_low": None,
        "ci_high": None,
        "n": None,
        "tolerance": None,
        "tol": None,
        "ref": None,
        "z": None,
        "verdict": NOT_COMPARABLE,
        "why": "",
        "method_check": "",
    }
    if m is None:
        row["why"] = f"metric {claim['metric']} not measured for {claim['target']}"
        return row
    row.update(value=m["value"], ci_low=m["ci_low"], ci_high=m["ci_high"], n=m["n"])
    cmp_ = claim["compare"]
    if cmp_ == "qualitative":
        row["why"] = "the paper gives no number"
        return row
    if not _num(m["value"]):
        row["why"] = m.get("method", "no value")
        return row
    v = m["value"]
    se = m["se"] if _num(m.get("se")) else 0.0
    if cmp_ == "value":
        tol = claim["tolerance"]
        row["tol"] = tol
        row["tolerance"] = f"+- {tol:g} ({_spell(claim.get('tolerance_reason', ''))})"
        row["verdict"] = REPRODUCED if abs(v - claim["paper"]) <= tol else NOT_REPRODUCED
        row["z"] = _z(v - claim["paper"], tol, se)
        return row
    ref = claim.get("reference")
    ref_name = f"{ref:g}" if ref is not None else claim.get("reference_metric")
    if ref is None:
        rm = tgt.get(claim["reference_metric"])
        ref = rm["value"] if rm else None
        if not _num(ref):
            row["why"] = f"reference metric {claim['reference_metric']} missing"
            return row
        row["paper"] = f"{cmp_} {claim['reference_metric']} ({ref:.4g})"
    else:
        row["paper"] = f"{cmp_} {ref_name}"
    row["ref"] = ref
    if cmp_ == "same":
        tol = claim["tolerance_rel"] * abs(ref)
        row["tol"] = tol
        row["tolerance"] = f"+- {tol:.3g} ({_spell(claim.get('tolerance_reason', ''))})"
        row["verdict"] = REPRODUCED if abs(v - ref) <= tol else NOT_REPRODUCED
        row["z"] = _z(v - ref, tol, se)
        return row
    lo, hi = m["ci_low"], m["ci_high"]
    if not (_num(lo) and _num(hi)):
        row["why"] = "no confidence interval"
        return row
    row["tolerance"] = "95 % CI wholly " + cmp_
    ok = hi < ref if cmp_ == "below" else lo > ref
    row["verdict"] = REPRODUCED if ok else NOT_REPRODUCED
    row["z"] = _z(v - ref, 0.0, se)
    return row


def _z(diff: float, tol: float, se: float) -> float | None:
    """z-distance (ours - paper) / sqrt(tolerance^2 + se^2): how far from the paper, in its own
    tolerance and our error combined (None where both are zero)."""
    d = math.hypot(tol, se)
    return diff / d if d > 0 else None


def method_check(claim: dict, metrics: dict, verdict: str) -> str:
    """The claim evaluated with each alternative analysis method (``alternatives:`` in
    paper_values.yaml: other metrics of the same quantity); names every one that flips the verdict."""
    flips, same = [], []
    for alt in claim.get("alternatives", []):
        r = evaluate(dict(claim, metric=alt, alternatives=[]), metrics)
        txt = f"{alt} = {_fmt(r['value'])}: {r['verdict']}"
        (flips if r["verdict"] != verdict else same).append(txt)
    if flips:
        return "METHOD-DEPENDENT: " + "; ".join(flips + same)
    return ("same verdict with " + "; ".join(same)) if same else ""


def scorecard(claims: dict, metrics: dict, protocols: dict | None = None) -> list[dict]:
    """Rows for every claim; with ``protocols`` = {name: {target: metrics}} one verdict column each."""
    rows = []
    for c in claims["claims"]:
        row = evaluate(c, metrics)
        row["method_check"] = method_check(c, metrics, row["verdict"])
        for name, pm in (protocols or {}).items():
            r = evaluate(c, pm)
            row[f"value[{name}]"] = r["value"]
            row[f"verdict[{name}]"] = r["verdict"]
        rows.append(row)
    return rows


def beyond_rows(entries: list[dict], metrics: dict) -> list[dict]:
    """The "beyond the paper" rows (paper_values.yaml ``beyond``): our value, 95 % CI and n, no
    paper value and no verdict; ``why`` says what the metric's method says where it has no value."""
    rows = []
    for b in entries or []:
        m = metrics.get(b["target"], {}).get("metrics", {}).get(b["metric"])
        row = {
            "id": b["id"],
            "description": b["description"],
            "target": b["target"],
            "metric": b["metric"],
            "unit": b.get("unit", ""),
            "value": None,
            "ci_low": None,
            "ci_high": None,
            "n": None,
            "why": f"metric {b['metric']} not measured for {b['target']}"
            if b["target"] in metrics
            else f"target {b['target']} not built (snakemake --cores 2 {b['target']}; the scorecard then reads it)",
        }
        if m is not None:
            row.update(
                value=m["value"],
                ci_low=m["ci_low"],
                ci_high=m["ci_high"],
                n=m["n"],
                why="" if _num(m["value"]) else m["method"],
            )
        rows.append(row)
    return rows


#: The verdict rule, printed at the top of every scorecard (the same as paper_values.yaml's header)
VERDICT_RULE = (
    "**Verdict rule.** A claim with a paper value is *reproduced* when |ours - paper| <= its tolerance; an ordering "
    "claim (below / above a reference) when our 95 % CI lies wholly on the claimed side; a claim without a number is "
    "*not comparable* (our number is shown).  The tolerance is the paper's own +- where it quotes one, else 10 % of "
    "the "
    'paper\'s value ("rel10": our criterion for a stochastic simulation whose protocol the paper leaves open), else '
    'the '
    "precision of a quoted number.  z = (ours - paper) / sqrt(tolerance^2 + se^2) is shown for scale only: it does not "
    "decide the verdict, so z = +1.2 can be reproduced or not depending on how much of it is our se."
)

#: the short codes of paper_values.yaml's tolerance reasons, spelled out in the scorecard
TOLERANCE_CODES = {"rel10": "10 % of the paper's value"}


def _spell(reason: str) -> str:
    """A tolerance reason with its short code spelled out ("rel10 of the D_l = 0 value" -> "10 % of ...")."""
    for code, words in TOLERANCE_CODES.items():
        if reason == code or reason.startswith(code + " ("):
            return words + reason[len(code):]
        if reason.startswith(code + " of "):
            return words.split(" of ")[0] + reason[len(code):]
    return reason


def miss_line(r: dict) -> str:
    """One line on a claim not reproduced: which way ours misses and by how much beyond the tolerance."""
    v, unit = r["value"], (" " + r["unit"]) if r["unit"] else ""
    paper_ = r["paper"]
    if isinstance(paper_, (int, float)) and _num(v) and r.get("tol") is not None:
        side = "above" if v > paper_ else "below"
        beyond = abs(v - paper_) - r["tol"]
        return (
            f"- **{r['id']}**: ours {_fmt(v)}{unit} is {_fmt(abs(v - paper_))}{unit} {side} the paper's "
            f"{_fmt(paper_)}{unit}, "
            f"{_fmt(beyond)}{unit} beyond the tolerance of +- {r['tol']:.3g}{unit}."
        )
    if r["tolerance"] and r["tolerance"].startswith("95 % CI wholly") and _num(r["ci_low"]) and _num(r["ci_high"]):
        return (
            f"- **{r['id']}**: the paper says it lies {r['paper']}; our 95 % CI [{_fmt(r['ci_low'])}, "
            f"{_fmt(r['ci_high'])}]{unit} "
            "does not."
        )
    if r.get("tol") is not None and _num(v) and _num(r.get("ref")):
        side = "above" if v > r["ref"] else "below"
        return (f"- **{r['id']}**: ours {_fmt(v)}{unit} is {_fmt(abs(v - r['ref']))}{unit} {side} the reference "
                f"{r['paper'].removeprefix('same ')}, beyond the tolerance of +- {r['tol']:.3g}{unit}.")
    return f"- **{r['id']}**: {r['verdict']}."


BEYOND_HEADER = "## Beyond the paper (no paper value: our value, 95 % CI and sample size)"


def _fmt(x, unit=""):
    if x is None:
        return ""
    if isinstance(x, float):
        return f"{x:.4g}"
    return str(x)


def to_csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue()


def summary(rows: list[dict], column: str = "verdict") -> dict:
    out = {REPRODUCED: 0, NOT_REPRODUCED: 0, NOT_COMPARABLE: 0}
    for r in rows:
        out[r[column]] += 1
    return out


def scenario_column(name: str) -> str:
    """The column of named scenario ``name`` built whole (results/scenarios/<name>/)."""
    return f"scenario {name}"


def reading_line(reading: dict | None) -> str:
    """Which reading a scorecard (and its index page) shows: the default, config.yaml overridden in
    place, or a named scenario with its overrides (replicate.scenarios)."""
    if not reading:
        return ""
    if reading.get("scenario"):
        over = "; ".join(reading.get("overlay") or []) or "no key differs from results/'s config"
        return f"Reading: scenario `{reading['scenario']}` (results/scenarios/{reading['scenario']}/): {over}."
    if reading.get("overridden"):
        return ("Reading: **non-default** -- config.yaml with overrides of " + ", ".join(reading["overridden"])
                + " (given with --configfile; results/ no longer holds config.yaml's reading).")
    return "Reading: the default (config.yaml)."


def to_markdown(rows: list[dict], context: list[dict] | None = None, protocols: list[str] | None = None,
                beyond: list[dict] | None = None, reading: dict | None = None) -> str:
    s = summary(rows)
    which = f"({reading['scenario']})" if reading and reading.get("scenario") else "(default protocol)"
    lines = [
        "# Scorecard: Kapadia & Kudrolli SPR model vs this replication",
        "",
        f"{len(rows)} claims: **{s[REPRODUCED]} reproduced**, **{s[NOT_REPRODUCED]} not reproduced**, "
        f"{s[NOT_COMPARABLE]} not comparable "
        f"{which}.",
        "",
    ]
    if reading_line(reading):
        lines += [reading_line(reading), ""]
    lines += [VERDICT_RULE, ""]
    if protocols:
        lines += [
            "Other readings, one column each (a protocol column is measured on the sensitivity study's smaller runs, "
            "so it "
            "evaluates only the claims those runs measure; a scenario column is that scenario's own whole build):",
            "",
        ]
    for p in protocols or []:
        sp = summary(rows, f"verdict[{p}]")
        kind = (f"- {p} (its own build, results/scenarios/{p.removeprefix('scenario ')}/)" if p.startswith("scenario ")
                else f"- protocol `{p}` (the sensitivity study's runs)")
        evaluated = sp[REPRODUCED] + sp[NOT_REPRODUCED]
        lines.append(
            f"{kind}: evaluates {evaluated} of {len(rows)} claims: {sp[REPRODUCED]} reproduced, {sp[NOT_REPRODUCED]} "
            "not "
            f"reproduced; {sp[NOT_COMPARABLE]} not comparable (no number in the paper, or not measured by these runs)"
        )
    if protocols:
        lines.append("")
    missed = [r for r in rows if r["verdict"] == NOT_REPRODUCED]
    if missed:
        lines += [f"**Not reproduced** ({len(missed)}), each in one line:", ""] + [miss_line(r) for r in missed] + [""]
    head = ["id", "claim", "paper", "ours", "95 % CI", "n", "tolerance", "z", "verdict", "other methods", "target"] + [
        f"{p}" for p in protocols or []
    ]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        ci = f"[{_fmt(r['ci_low'])}, {_fmt(r['ci_high'])}]" if r["ci_low"] is not None else ""
        verdict = r["verdict"] + (f" ({r['why']})" if r["why"] and r["verdict"] == NOT_COMPARABLE else "")
        cells = [
            r["id"],
            r["description"],
            _fmt(r["paper"]) + (f" {r['unit']}" if r["unit"] and isinstance(r["paper"], (int, float)) else ""),
            _fmt(r["value"]) + (f" {r['unit']}" if r["unit"] and r["value"] is not None else ""),
            ci,
            _fmt(r["n"]),
            r["tolerance"] or "",
            f"{r['z']:+.1f}" if r["z"] is not None else "",
            verdict,
            r["method_check"],
            r["target"],
        ]
        cells += [f"{_fmt(r[f'value[{p}]'])}: {r[f'verdict[{p}]']}" for p in protocols or []]
        lines.append("| " + " | ".join(c.replace("|", "/") for c in cells) + " |")
    if beyond:
        lines += [
            "",
            BEYOND_HEADER,
            "",
            "| id | what | ours | 95 % CI | n | unit | note | target |",
            "|---|---|---|---|---|---|---|---|",
        ]
        for r in beyond:
            ci = f"[{_fmt(r['ci_low'])}, {_fmt(r['ci_high'])}]" if r["ci_low"] is not None else ""
            cells = [r["id"], r["description"], _fmt(r["value"]), ci, _fmt(r["n"]), r["unit"], r["why"], r["target"]]
            lines.append("| " + " | ".join(c.replace("|", "/") for c in cells) + " |")
    if context:
        lines += [
            "",
            "## The experiment (context, not claims about the model)",
            "",
            "| id | what | value | where |",
            "|---|---|---|---|",
        ]
        for c in context:
            pm = f" +- {c['pm']:g}" if c.get("pm") is not None else ""
            lines.append(f"| {c['id']} | {c['description']} | {c['paper']:g}{pm} {c.get('unit', '')} | {c['where']} |")
    return "\n".join(lines) + "\n"
