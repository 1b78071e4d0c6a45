"""The paper-vs-replica scorecard: every claim of workflow/paper_values.yaml against our metrics.

Verdicts (an equivalence test decided by the interval, never by the point):

* *reproduced*: our 95 % CI lies wholly inside the claim's band (the paper's value +- its tolerance;
  for an ordering claim the half-line it names);
* *not reproduced*: our 95 % CI lies wholly outside the band;
* *inconclusive*: the CI straddles an edge of the band (each such row says which edge and how much
  more data would decide it, :func:`decide_line`);
* *not comparable*: a qualitative claim, or a metric that could not be measured (our number shown).

A claim against another of our metrics (``reference_metric``: "sd with D_l below sd without",
"<tau> the same with and without D_l") is decided on the CI of the *difference*, with the errors of
both sides: the two metrics come from independent runs (each claim says why, ``reference_independent``),
so se(diff) = sqrt(se_a^2 + se_b^2) and the CI is diff +- 1.96 se(diff).

Each claim carries a class (``class``: ``simulation`` result, ``model_check`` of the stated law solved or
imposed, ``symmetry_check`` fixed for any mirror-symmetric simulation) and a kind of quantity
(``kind``: ``scale`` -- times, speeds, Pe -- and ``spread`` -- the width of an angle's distribution,
unchanged by the mirror psi -> pi/2 - psi -- may have relative tolerances; ``angle`` never does, so
that a claim and its mirror image get the same band).  The headline counts simulation results only,
a mirror twin (``twin_of``) once.
"""
from __future__ import annotations

import csv
import io
import math

from . import paper

REPRODUCED = "reproduced"
NOT_REPRODUCED = "not reproduced"
INCONCLUSIVE = "inconclusive"
NOT_COMPARABLE = "not comparable"
VERDICTS = (REPRODUCED, INCONCLUSIVE, NOT_REPRODUCED, NOT_COMPARABLE)

SIMULATION, MODEL_CHECK, SYMMETRY_CHECK, ANALOGUE = paper.CLASSES
CLASSES = paper.CLASSES
CLASS_WORDS = {SIMULATION: "simulation result", MODEL_CHECK: "model check", SYMMETRY_CHECK: "symmetry check",
               ANALOGUE: "model analogue of an experiment"}
CLASS_PLURAL = {SIMULATION: "simulation results", MODEL_CHECK: "model checks", SYMMETRY_CHECK: "symmetry checks",
                ANALOGUE: "model analogues of an experiment"}
#: what a comparison tests (issue 49, "what the counts contain"): :func:`form`
FORMS = ("a value within its band", "an equality of two of ours", "an ordering", "a bound", "a sign", "no number")
KINDS = ("scale", "spread", "angle", "ordinal")

#: Two-sided 95 % standard-normal quantile (replicate.fits.Z95; written here so that this module
#: imports nothing heavy)
Z95 = 1.959963984540054

PAPER_VALUES = paper.PAPER_VALUES


def load_claims(path=PAPER_VALUES) -> dict:
    """The claims and context of ``path`` (replicate.paper reads and checks it)."""
    return paper.load(path)


def _num(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def _bound(x):
    """A CI bound as a float: +-inf kept (an interval open on one side), None where missing."""
    return float(x) if isinstance(x, (int, float)) and not math.isnan(x) else None


def interval_verdict(lo: float, hi: float, band_lo: float, band_hi: float) -> str:
    """The three-level equivalence verdict of the interval [lo, hi] against the band [band_lo, band_hi]
    (either edge may be infinite): wholly inside, wholly outside, or straddling an edge."""
    if band_lo <= lo and hi <= band_hi:
        return REPRODUCED
    if hi < band_lo or lo > band_hi:
        return NOT_REPRODUCED
    return INCONCLUSIVE


def unmet(wanted: dict | None, runs: dict | None) -> str:
    """Why a target's runs do not meet the paper's conditions of its claims (``conditions:`` in
    paper_values.yaml, role -> {shape, size_mm, Pe, D_l}; ``runs`` the metrics' ``conditions``, role
    -> the conditions of each run), or "" where they do or either is not known."""
    if not wanted or runs is None:
        return ""
    for role, cond in wanted.items():
        for run in runs.get(role) or []:
            if run is None:
                continue
            for k, v in cond.items():
                got = run.get(k)
                same = got == v if isinstance(v, str) else got is not None and math.isclose(got, v, rel_tol=1e-9)
                if not same:
                    return f"our {role} run has {k} = {got}, the paper's claim is for {k} = {v}"
    return ""


def evaluate(claim: dict, metrics: dict) -> dict:
    """One scorecard row for ``claim`` given ``metrics`` = {target: metrics JSON}."""
    tgt = metrics.get(claim["target"], {}).get("metrics", {})
    m = tgt.get(claim["metric"])
    row = {
        "id": claim["id"],
        "description": claim["description"],
        "class": claim.get("class", SIMULATION),
        "kind": claim.get("kind", ""),
        "twin_of": claim.get("twin_of", ""),
        "target": claim["target"],
        "metric": claim["metric"],
        "unit": claim.get("unit", ""),
        "paper": claim.get("paper"),
        "value": None,
        "ci_low": None,
        "ci_high": None,
        "n": None,
        "n_of": "",
        "tolerance": None,
        "tol": None,
        "ref": None,
        "compared": "",
        "cmp_value": None,
        "cmp_low": None,
        "cmp_high": None,
        "band_low": None,
        "band_high": None,
        "z": None,
        "verdict": NOT_COMPARABLE,
        "why": "",
        "decide": "",
        "method_check": "",
    }
    if m is None:
        row["why"] = f"metric {claim['metric']} not measured for {claim['target']}"
        return row
    row.update(value=m["value"], ci_low=m["ci_low"], ci_high=m["ci_high"], n=m["n"], n_of=m.get("n_of", ""))
    why = unmet(claim.get("conditions"), metrics.get(claim["target"], {}).get("conditions"))
    if why:
        row["why"] = why
        return row
    cmp_ = claim["compare"]
    if cmp_ == "qualitative":
        row["why"] = "the paper gives no number"
        return row
    if not _num(m["value"]):
        row["why"] = m.get("method", "no value")
        return row
    v = m["value"]
    se = m["se"] if _num(m.get("se")) else None
    lo, hi = _bound(m["ci_low"]), _bound(m["ci_high"])
    ref = claim.get("reference")
    if cmp_ == "value":
        tol = claim["tolerance"]
        row["tol"] = tol
        row["tolerance"] = f"+- {tol:g} ({_spell(claim.get('tolerance_reason', ''))})"
        band = (claim["paper"] - tol, claim["paper"] + tol)
        row["z"] = _z(v - claim["paper"], tol, se or 0.0)
        row["compared"] = "ours"
        return _decide(row, v, lo, hi, band)
    if ref is None:  # against another of our metrics: the CI of the difference
        rm = tgt.get(claim["reference_metric"])
        if not (rm and _num(rm.get("value"))):
            row["why"] = f"reference metric {claim['reference_metric']} missing"
            return row
        ref = rm["value"]
        row["paper"] = f"{cmp_} {claim['reference_metric']} ({ref:.4g})"
        row["ref"] = ref
        rse = rm["se"] if _num(rm.get("se")) else None
        if se is None or rse is None:
            row["verdict"] = INCONCLUSIVE
            row["why"] = "no standard error on one side of the difference"
            return row
        d, dse = v - ref, math.hypot(se, rse)
        row["compared"] = f"{claim['metric']} - {claim['reference_metric']}"
        row["z"] = _z(d, 0.0, dse)
        if cmp_ == "same":
            tol = claim["tolerance_rel"] * abs(ref)
            row["tol"] = tol
            row["tolerance"] = f"difference within +- {tol:.3g} ({_spell(claim.get('tolerance_reason', ''))})"
            band = (-tol, tol)
        else:
            row["tolerance"] = f"95 % CI of the difference wholly {cmp_} 0"
            band = (-math.inf, 0.0) if cmp_ == "below" else (0.0, math.inf)
        return _decide(row, d, d - Z95 * dse, d + Z95 * dse, band)
    row["paper"] = f"{cmp_} {ref:g}"
    row["ref"] = ref
    row["tolerance"] = f"95 % CI wholly {cmp_} {ref:g}"
    row["compared"] = "ours"
    row["z"] = _z(v - ref, 0.0, se or 0.0)
    band = (-math.inf, ref) if cmp_ == "below" else (ref, math.inf)
    return _decide(row, v, lo, hi, band)


def _decide(row: dict, v: float, lo, hi, band) -> dict:
    """Fill the compared interval, the band and the verdict of ``row`` (a missing CI: inconclusive)."""
    row.update(cmp_value=v, cmp_low=lo, cmp_high=hi, band_low=band[0], band_high=band[1])
    if lo is None or hi is None:
        row["verdict"] = INCONCLUSIVE
        row["why"] = "no confidence interval"
        return row
    row["verdict"] = interval_verdict(lo, hi, *band)
    if row["verdict"] == INCONCLUSIVE:
        row["decide"] = decide_line(v, lo, hi, band)
    return row


def decide_line(v: float, lo: float, hi: float, band) -> str:
    """What would decide an inconclusive comparison: the band's edge inside [lo, hi], where the
    estimate lies from it, and how much more data would put the whole CI on that side, if the
    estimate stays where it is and the CI narrows as 1/sqrt(n) (a statement of scale, not a promise)."""
    edges = [e for e in band if math.isfinite(e) and lo <= e <= hi]
    if not edges:
        return "the CI is not finite"
    e = min(edges, key=lambda x: abs(x - v))
    which = "upper" if e == band[1] else "lower"
    d = abs(v - e)
    half = (v - lo) if v > e else (hi - v)  # the CI's half on the edge's side
    inside = band[0] <= v <= band[1]
    would = REPRODUCED if inside else NOT_REPRODUCED
    if d == 0 or not math.isfinite(half):
        return f"straddles the band's {which} edge {e:.4g}, with our estimate on it: no amount of data decides it"
    factor = (half / d) ** 2
    return (
        f"straddles the band's {which} edge {e:.4g}; ours lies {d:.3g} {'inside' if inside else 'outside'} it, "
        f"so about {_times(factor)} the data would make it {would} (if the estimate stays where it is)"
    )


def _times(factor: float) -> str:
    """"2.3 times", "58 times", "160 times": two significant digits, no exponent."""
    f = max(factor, 1.0)
    return f"{f:.2g} times" if f < 100 else f"{float(f'{f:.2g}'):.0f} times"


def _z(diff: float, tol: float, se: float) -> float | None:
    """z-distance (ours - paper) / sqrt(tolerance^2 + se^2): how far from the paper, in its own
    tolerance and our error combined (None where both are zero).  Shown for scale; the readings
    search scores with it (replicate.readings.design); it decides no verdict."""
    d = math.hypot(tol, se)
    return diff / d if d > 0 else None


def mirrored(claim: dict, m: dict) -> tuple[dict, dict]:
    """A value claim on an angle and its metric seen in the mirror psi -> pi/2 - psi (the corner's
    symmetry): the paper's value and our estimate and CI mirrored, the tolerance unchanged.  Used
    by the tests: a claim and its mirror image must get the same verdict."""
    c = dict(claim, paper=math.pi / 2 - claim["paper"])
    def flip(v):
        return None if v is None else math.pi / 2 - v

    mm = dict(m, value=flip(m["value"]), ci_low=flip(m["ci_high"]), ci_high=flip(m["ci_low"]))
    return c, mm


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
    cond = claims.get("conditions") or {}
    for c in claims["claims"]:
        c = dict(c, conditions=cond.get(c["target"]))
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
    "**Verdict rule.** An equivalence test on our 95 % confidence interval: "
    "a claim is *reproduced* when the whole CI lies inside the claim's band "
    "(the paper's value +- its tolerance, or for an ordering claim the side it names), "
    "*not reproduced* when the whole CI lies outside it, "
    "and *inconclusive* when the CI straddles an edge "
    "(each such row says which edge, and how much more data would decide it).  "
    "A claim comparing two of our numbers (A below B, A the same as B) is decided on the CI of the difference A - B, "
    "with the errors of both sides (independent runs: se = sqrt(se_A^2 + se_B^2)).  "
    "The tolerance is the paper's own +- where it quotes one; else, for an angle, "
    "an absolute tolerance that is the same for a claim and its mirror image psi -> pi/2 - psi "
    "(10 % of the corner's half-angle pi/4, 0.0785 rad) or the precision of a quoted number; "
    "for a scale quantity (a time, a speed, Pe, the width of a distribution) 10 % of the paper's value "
    "(\"rel10\": our criterion for a stochastic simulation whose protocol the paper leaves open).  "
    "The headline counts simulation results only, a mirror twin once; "
    "checks of the model's own law and of the corner's mirror symmetry are listed apart.  "
    "z = (ours - paper) / sqrt(tolerance^2 + se^2) is shown for scale only."
)

#: the short codes of paper_values.yaml's tolerance reasons, spelled out in the scorecard
TOLERANCE_CODES = {"rel10": "10 % of the paper's value", "angle_pi40": "10 % of the corner's half-angle pi/4"}


def _spell(reason: str) -> str:
    """A tolerance reason with its short code spelled out ("rel10 of the D_l = 0 value" -> "10 % of ...")."""
    for code, words in TOLERANCE_CODES.items():
        if reason == code or reason.startswith(code + " ("):
            return words + reason[len(code):]
        if reason.startswith(code + " of "):
            return words.split(" of ")[0] + reason[len(code):]
    return reason


def _band_text(r: dict, unit: str) -> str:
    lo, hi = r["band_low"], r["band_high"]
    if lo is not None and math.isinf(lo):
        return f"below {_fmt(hi)}{unit}"
    if hi is not None and math.isinf(hi):
        return f"above {_fmt(lo)}{unit}"
    return f"[{_fmt(lo)}, {_fmt(hi)}]{unit}"


def miss_line(r: dict) -> str:
    """One line on a claim not reproduced or inconclusive: what was compared, its CI against the band,
    and (inconclusive) what would decide it."""
    unit = (" " + r["unit"]) if r["unit"] else ""
    what = "ours" if r["compared"] in ("", "ours") else f"the difference {r['compared']}"
    if r["cmp_low"] is None or r["cmp_high"] is None:
        return f"- **{r['id']}**: {r['verdict']} ({r['why'] or 'no interval'})."
    ci = f"[{_fmt(r['cmp_low'])}, {_fmt(r['cmp_high'])}]{unit}"
    head = f"- **{r['id']}**: {what} {_fmt(r['cmp_value'])}{unit}, 95 % CI {ci}, against the band {_band_text(r, unit)}"
    if r["verdict"] == NOT_REPRODUCED:
        paper_ = r["paper"]
        if isinstance(paper_, (int, float)) and r.get("tol") is not None:
            side = "above" if r["cmp_value"] > paper_ else "below"
            beyond = abs(r["cmp_value"] - paper_) - r["tol"]
            return (f"{head}: wholly {side} it; "
                    f"ours is {_fmt(abs(r['cmp_value'] - paper_))}{unit} {side} the paper's {_fmt(paper_)}{unit}, "
                    f"{_fmt(beyond)}{unit} beyond the tolerance of +- {r['tol']:.3g}{unit}.")
        return f"{head}: wholly outside it."
    if r["verdict"] == INCONCLUSIVE:
        return f"{head}: {r['decide'] or r['why']}."
    return f"{head}: {r['verdict']}."


def counted(rows: list[dict], column: str = "verdict") -> dict[str, tuple[str, str]]:
    """The verdict each claim is counted with: claim id -> (class, verdict), a mirror twin once under
    its primary's id (a pair whose two verdicts differ counts as inconclusive).  The one twin rule of
    every count (the headline, the family scenarios' table: replicate.discussion)."""
    out = {}
    for r in rows:
        if r.get("twin_of"):
            continue
        v = r[column]
        twins = [t for t in rows if t.get("twin_of") == r["id"]]
        if any(t[column] != v for t in twins):
            v = INCONCLUSIVE
        out[r["id"]] = (r.get("class") or SIMULATION, v)
    return out


def form(r: dict) -> str:
    """What a scorecard row's comparison tests (one of FORMS): our value against the paper's band, two of our
    numbers equal within a band ('same'), one of ours above or below another (an ordering), ours beyond a
    stated number (a bound) or beyond 0 (a sign), or nothing to compare ('qualitative')."""
    paper_text, compared = str(r.get("paper") or ""), str(r.get("compared") or "")
    if not compared:
        return FORMS[5]
    if paper_text.startswith("same"):
        return FORMS[1]
    if not paper_text.startswith(("above", "below")):
        return FORMS[0]
    if compared != "ours":
        return FORMS[2]
    return FORMS[4] if float(r.get("ref") or 0) == 0 else FORMS[3]


def reproduced_forms(rows: list[dict], column: str = "verdict") -> dict[str, int]:
    """The simulation results reproduced (counted as the headline counts them: :func:`counted`), by what
    their comparison tests (:func:`form`); the forms with none left out."""
    by_id = {r["id"]: r for r in rows}
    out = {f: 0 for f in FORMS}
    for cid, (cls, v) in counted(rows, column).items():
        if cls == SIMULATION and v == REPRODUCED:
            out[form(by_id[cid])] += 1
    return {f: n for f, n in out.items() if n}


def headline(rows: list[dict], column: str = "verdict") -> dict:
    """The counts the headline states: simulation results only, a mirror twin counted once (a pair
    whose two verdicts differ counts as inconclusive: :func:`counted`), and the checks apart, by class."""
    out = {c: {v: 0 for v in VERDICTS} for c in CLASSES}
    for cls, v in counted(rows, column).values():
        out[cls][v] += 1
    return out


def headline_line(rows: list[dict], which: str = "(default reading)") -> str:
    """The scorecard's first sentence (the index page and the article read it from here)."""
    h = headline(rows)
    sim = h[SIMULATION]
    n_sim = sum(sim.values())
    checks = "; ".join(
        f"{CLASS_PLURAL[c]}: {h[c][REPRODUCED]} of {sum(h[c].values())} reproduced"
        + (f", {h[c][INCONCLUSIVE]} inconclusive" if h[c][INCONCLUSIVE] else "")
        + (f", {h[c][NOT_REPRODUCED]} not" if h[c][NOT_REPRODUCED] else "")
        + (f", {h[c][NOT_COMPARABLE]} not comparable" if h[c][NOT_COMPARABLE] else "")
        for c in (MODEL_CHECK, SYMMETRY_CHECK, ANALOGUE) if sum(h[c].values())
    )
    twins = sum(1 for r in rows if r.get("twin_of"))
    forms = reproduced_forms(rows)
    what = f" ({', '.join(f'{n} {f}' for f, n in forms.items())})" if forms else ""
    return (
        f"Simulation results {which}: **{sim[REPRODUCED]} of {n_sim - sim[NOT_COMPARABLE]} with a number "
        f"reproduced**{what}, "
        f"**{sim[INCONCLUSIVE]} inconclusive**, **{sim[NOT_REPRODUCED]} not reproduced**, "
        f"{sim[NOT_COMPARABLE]} without a number to compare "
        f"({twins} mirror twin{'s' if twins != 1 else ''} counted once; {len(rows)} claims in all).  Not counted: "
        f"{checks}."
    )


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
    out = {v: 0 for v in VERDICTS}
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
    which = f"({reading['scenario']})" if reading and reading.get("scenario") else "(default reading)"
    lines = [
        "# Scorecard: Kapadia & Kudrolli SPR model vs this replication",
        "",
        headline_line(rows, which),
        "",
    ]
    if reading_line(reading):
        lines += [reading_line(reading), ""]
    lines += [VERDICT_RULE, ""]
    if protocols:
        lines += [
            "Other readings, one column each "
            "(a protocol column is measured on the sensitivity study's smaller runs, "
            "so it evaluates only the claims those runs measure; "
            "a scenario column is that scenario's own whole build):",
            "",
        ]
    for p in protocols or []:
        sp = summary(rows, f"verdict[{p}]")
        kind = (f"- {p} (its own build, results/scenarios/{p.removeprefix('scenario ')}/)" if p.startswith("scenario ")
                else f"- protocol `{p}` (the sensitivity study's runs)")
        evaluated = sp[REPRODUCED] + sp[NOT_REPRODUCED] + sp[INCONCLUSIVE]
        lines.append(
            f"{kind}: evaluates {evaluated} of {len(rows)} claims: {sp[REPRODUCED]} reproduced, "
            f"{sp[INCONCLUSIVE]} inconclusive, {sp[NOT_REPRODUCED]} not reproduced; "
            f"{sp[NOT_COMPARABLE]} not comparable (no number in the paper, or not measured by these runs)"
        )
    if protocols:
        lines.append("")
    counts = headline(rows)
    for verdict, title in ((NOT_REPRODUCED, "Not reproduced"), (INCONCLUSIVE, "Inconclusive")):
        missed = [r for r in rows if r["verdict"] == verdict]
        if missed:
            # the list holds claims, the headline counts results (issue 52: the two numbers differ, and say why)
            k = counts[SIMULATION][verdict]
            note = (f"{len(missed)} claim{'s' if len(missed) != 1 else ''}, each in one line; the headline counts "
                    f"{k} simulation result{'s' if k != 1 else ''} {verdict}: a mirror twin once, a pair whose "
                    "verdicts differ as inconclusive, and the checks apart")
            lines += [f"**{title}** ({note}):", ""] + [miss_line(r) for r in missed] + [""]
    head = ["id", "claim", "class", "paper", "ours", "95 % CI", "n", "tolerance", "z", "verdict", "other methods",
            "target"] + [
        f"{p}" for p in protocols or []
    ]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        ci = f"[{_fmt(r['ci_low'])}, {_fmt(r['ci_high'])}]" if r["ci_low"] is not None else ""
        verdict = r["verdict"] + (f" ({r['why']})" if r["why"] and r["verdict"] == NOT_COMPARABLE else "")
        cells = [
            r["id"],
            r["description"],
            CLASS_WORDS.get(r["class"], r["class"]) + (f" (mirror twin of {r['twin_of']})" if r["twin_of"] else ""),
            _fmt(r["paper"]) + (f" {r['unit']}" if r["unit"] and isinstance(r["paper"], (int, float)) else ""),
            _fmt(r["value"]) + (f" {r['unit']}" if r["unit"] and r["value"] is not None else ""),
            ci,
            _fmt(r["n"]) + (f" {r['n_of']}" if r["n_of"] and r["n"] is not None else ""),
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
