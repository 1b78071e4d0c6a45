"""The article's discussion of the discrepancy, computed from what the build wrote: no
number in it is typed.

Four parts, each a table the article prints:

- :func:`open_choices` -- <tau>(Pe 13), tau_a, tau_b, the circle's mean |psi_b| and Pe(37 s) under each
  open choice, varied alone (the sensitivity study, ``results/metrics/sensitivity.json``);
- :func:`split_by_pe` and :func:`pe_matches` -- tau_a, tau_b and tau_b/tau_a against Pe (fig5's sweep,
  its ``tau_a_Pe*`` metrics): whether any Pe gives the paper's P(tau), not only its <tau>;
- :func:`circle_by_sliding` -- the circle's mean |psi_b| under each head-sliding realisation;
- :func:`questions` -- "what we would ask the authors": the open choices whose effect, alone, on some
  claim exceeds that claim's tolerance (the sensitivity study's effect against the scorecard's
  tolerance, and significant: |z| >= replicate.sensitivity.Z_SIGNIFICANT).

The readings search's part is read from its record (:mod:`replicate.records.record`).
"""
from __future__ import annotations

import math
import re

from . import scorecard
from .scorecard import Z95
from .sensitivity import Z_SIGNIFICANT

#: the sensitivity study's numbers the discussion tabulates (replicate.sensitivity.NUMBERS keys)
TABLED = ("tau13", "tau_a", "tau_b", "circle", "pe37")


def _ok(m) -> bool:
    return bool(m) and m.get("value") is not None and math.isfinite(float(m["value"]))


def open_choices(sens: dict) -> list[dict]:
    """One row per point of the sensitivity study (the default first): its choice, value and the
    tabled numbers (metric dicts, value and 95 % CI)."""
    pts = sens.get("points", {})
    order = ["default"] + [k for k in pts if k != "default"]
    return [
        {"choice": pts[k]["choice"], "label": pts[k]["label"], "numbers": {n: pts[k]["numbers"].get(n) for n in TABLED}}
        for k in order
        if k in pts
    ]


def circle_by_sliding(sens: dict, default_sliding: str) -> list[dict]:
    """The circle's mean |psi_b| under each head-sliding realisation (the default's and the study's
    variants of model.sliding)."""
    pts = sens.get("points", {})
    rows = [{"sliding": default_sliding, "circle": pts.get("default", {}).get("numbers", {}).get("circle")}]
    rows += [
        {"sliding": p["label"], "circle": p["numbers"].get("circle")}
        for p in pts.values()
        if p["choice"] == "head-sliding realisation"
    ]
    return [r for r in rows if r["circle"]]


def split_by_pe(m5: dict) -> list[dict]:
    """fig5's sweep: <tau>, tau_a, tau_b and tau_b/tau_a at every Pe (metrics of replicate.figures.fig5)."""
    pes = sorted(float(x.group(1)) for k in m5 if (x := re.fullmatch(r"tau_a_Pe([\d.]+)", k)))
    return [
        {"Pe": pe, **{key: m5.get(f"{key}_Pe{pe:g}") for key in ("mean_tau", "tau_a", "tau_b", "tau_ratio")}}
        for pe in pes
    ]


def _inside(m, lo: float, hi: float) -> str:
    """The verdict rule of the scorecard on one metric and a band: 'yes' (the whole CI inside),
    'no' (wholly outside), 'inconclusive' (across an edge, or no CI), 'missing' (no estimate)."""
    if not _ok(m):
        return "missing"
    if m.get("ci_low") is None or m.get("ci_high") is None:
        return "inconclusive"
    a, b = float(m["ci_low"]), float(m["ci_high"])
    if lo <= a and b <= hi:
        return "yes"
    return "no" if b < lo or a > hi else "inconclusive"


def pe_matches(rows: list[dict], bands: dict) -> dict:
    """At which Pe of the sweep each of tau_a, tau_b, tau_b/tau_a lies in the paper's band (the
    scorecard's rule: 'yes' = CI inside), where each is not excluded (CI not wholly outside), and at
    which Pe none is excluded.  ``bands``: key -> (low, high); the paper states no ratio, so the
    ratio's band is the one its two claims' bands imply (:func:`ratio_band`)."""
    v = {k: {r["Pe"]: _inside(r[k], *bands[k]) for r in rows} for k in bands}
    out = {k: [pe for pe, x in v[k].items() if x == "yes"] for k in bands}
    possible = {k: [pe for pe, x in v[k].items() if x in ("yes", "inconclusive")] for k in bands}
    missing = {k: [pe for pe, x in v[k].items() if x == "missing"] for k in bands}
    both = [r["Pe"] for r in rows if all(v[k][r["Pe"]] in ("yes", "inconclusive") for k in bands)]
    fitted = [r for r in rows if _ok(r["tau_a"]) and _ok(r["tau_b"])]
    spans = {k: (min(float(r[k]["value"]) for r in fitted), max(float(r[k]["value"]) for r in fitted)) if fitted
             else None for k in ("tau_a", "tau_b")}
    crossing = None  # where tau_b passes the paper's value, between two Pe of the sweep: tau_a there
    mid = 0.5 * (bands["tau_b"][0] + bands["tau_b"][1])
    for r0, r1 in zip(fitted, fitted[1:]):
        b0, b1 = float(r0["tau_b"]["value"]), float(r1["tau_b"]["value"])
        if (b0 - mid) * (b1 - mid) <= 0:
            crossing = {"pe": (r0["Pe"], r1["Pe"]), "tau_a": (r0["tau_a"], r1["tau_a"])}
            break
    return {"inside": out, "not_excluded": possible, "missing": missing, "all_not_excluded": both,
            "spans": spans, "fitted_pe": [r["Pe"] for r in fitted], "tau_b_crossing": crossing}


def ratio_band(a: tuple, b: tuple) -> tuple:
    """The band of tau_b/tau_a that the claims' bands of tau_a (``a``) and tau_b (``b``) imply."""
    return (b[0] / a[1], b[1] / a[0])


def _effects(sens: dict, claims: dict, numbers: list[tuple]):
    """Every sensitivity row on a claim's own number (its scorecard metric: not another fit method's number of
    the same quantity, referee 2026-12-24), with the claim, its tolerance, the effect's 95 % CI (effect +- Z95
    x se) and whether the variant's own interval is open (a crossing some replicates never reach)."""
    metric_of = {n[0]: (n[2], n[4]) for n in numbers}
    pts = sens.get("points", {})
    for r in sens.get("rows", []):
        if r["choice"] == "protocol":  # a declared scenario sets several choices at once: not one open choice
            continue
        metric, cid = metric_of.get(r["number"], (None, None))
        c = claims.get(cid)
        if c is None or r.get("effect") is None or r.get("se") is None:
            continue
        if c.get("metric") and metric != c["metric"]:
            continue
        try:
            tol = float(c.get("tol"))
        except (TypeError, ValueError):
            continue
        num = (pts.get(r["variant"], {}).get("numbers") or {}).get(r["number"]) or {}
        opened = num.get("value") is not None and (num.get("ci_low") is None or num.get("ci_high") is None)
        lo, hi = r["effect"] - Z95 * r["se"], r["effect"] + Z95 * r["se"]
        yield r, cid, c, tol, lo, hi, opened


def questions(sens: dict, claims: dict, numbers: list[tuple], choices: dict | None = None) -> list[dict]:
    """The choices whose effect alone on a claim lies beyond its tolerance, decided: the effect's whole 95 % CI
    outside +- the tolerance, the variant's own interval closed, and |z| >= Z_SIGNIFICANT (an effect whose CI
    straddles the tolerance, or rests on an open interval, is undecided: :func:`choice_status`).  Per choice,
    the claims it moves so (the largest effect per claim, with its CI), and the choice as ``choices:``
    declares it (its key, the paper's words, whether the paper states its value, the question that would
    settle it).  ``claims``: scorecard rows by id (with ``tol`` and ``metric``); ``numbers``:
    replicate.sensitivity.NUMBERS; ``choices``: the config's ``choices:``."""
    out: dict = {}
    for r, cid, c, tol, lo, hi, opened in _effects(sens, claims, numbers):
        if opened or abs(r.get("z") or 0) < Z_SIGNIFICANT or not (lo > tol or hi < -tol):
            continue
        e = out.setdefault(r["choice"], {})
        old = e.get(cid)
        if old is None or abs(r["effect"]) > abs(old["effect"]):
            e[cid] = {"claim": cid, "description": c["description"], "effect": r["effect"], "tolerance": tol,
                      "label": r["label"], "unit": c.get("unit", ""), "se": r["se"], "ci_low": lo, "ci_high": hi}
    declared = {c["what"]: c for c in (choices or {}).values()}
    return [{"choice": ch, "declared": declared.get(ch, {}),
             "claims": sorted(v.values(), key=lambda x: -abs(x["effect"]) / x["tolerance"])}
            for ch, v in sorted(out.items(), key=lambda kv: -max(abs(x["effect"]) / x["tolerance"]
                                                                 for x in kv[1].values()))]


def choice_status(sens: dict, claims: dict, numbers: list[tuple], choices: dict) -> dict[str, str]:
    """What the sensitivity study says of each declared choice (by its ``what``): 'moves a claim' (decided,
    :func:`questions`), 'undecided' (an effect beyond the tolerance whose CI straddles it or rests on an open
    interval), 'within tolerance' (every effect's CI inside +- the tolerance), 'not decided' (neither), or
    'not varied' (no alternative in the study)."""
    moved = {q["choice"] for q in questions(sens, claims, numbers, choices)}
    seen: dict = {}
    for r, _cid, _c, tol, lo, hi, opened in _effects(sens, claims, numbers):
        s = seen.setdefault(r["choice"], {"beyond": False, "inside": True})
        if abs(r["effect"]) > tol:
            s["beyond"] = True
        if opened or not (-tol <= lo and hi <= tol):
            s["inside"] = False
    out = {}
    for c in choices.values():
        w = c["what"]
        if w in moved:
            out[w] = "moves a claim"
        elif w not in seen:
            out[w] = "not varied"
        elif seen[w]["beyond"]:
            out[w] = "undecided"
        else:
            out[w] = "within tolerance" if seen[w]["inside"] else "not decided"
    return out


def family_scenarios(rec: dict | None) -> dict | None:
    """The family scenarios' whole builds (the record's ``family_scenarios``): per scenario its
    calibration verdicts and, over the paper's simulation results not used to calibrate (a mirror
    twin counted once, as the scorecard's headline counts), how many it reproduces and which; then
    the held-out claims with a number that no family scenario reproduces, and those with no number
    to compare in any (the paper's qualitative claims).  None where the record has none."""
    fam = (rec or {}).get("family_scenarios")
    if not fam:
        return None
    rows, held_ids, verdicts = [], None, {}
    for name, s in sorted(fam["scenarios"].items(), key=lambda kv: kv[1]["group"]):
        calib = set(s.get("calibration_claims") or [])
        # the scorecard's own count (a mirror twin once; a pair that disagrees is inconclusive)
        held = {i: v for i, (cls, v) in scorecard.counted(s["claims"]).items()
                if cls == "simulation" and i not in calib}
        verdicts[name] = held
        held_ids = list(held) if held_ids is None else [i for i in held_ids if i in held]
        count = {v: sum(x == v for x in held.values()) for v in ("reproduced", "not reproduced", "inconclusive",
                                                                "not comparable")}
        rows.append({"name": name, "group": s["group"], "describe": s["describe"], "held": len(held), **{
            k.replace(" ", "_"): n for k, n in count.items()},
            "reproduced_ids": [i for i, v in held.items() if v == "reproduced"],
            "calibration": [(c["id"], c["verdict"]) for c in s["claims"] if c["id"] in calib],
            # the model's own law in the whole build (referee: a representative can break it)
            "checks_failed": [i for i, (cls, v) in scorecard.counted(s["claims"]).items()
                              if cls == scorecard.MODEL_CHECK and v == scorecard.NOT_REPRODUCED]})
    by_id = {i: [r["name"] for r in rows if i in r["reproduced_ids"]] for i in held_ids or []}
    never = set(held_ids or [])  # no number to compare in any scenario (the paper gives none)
    for s in fam["scenarios"].values():
        never -= {c["id"] for c in s["claims"] if c["verdict"] != "not comparable"}
    comparable = [i for i in by_id if i not in never]
    # per held-out claim: how many scenarios reproduce it, are inconclusive, do not reproduce it
    tally = {i: {v: sum(verdicts[n].get(i) == v for n in verdicts) for v in ("reproduced", "inconclusive",
                                                                              "not reproduced")}
             for i in comparable}
    calibrated_whole = [r["name"] for r in rows if r["calibration"]
                        and all(v == scorecard.REPRODUCED for _, v in r["calibration"])]
    return {"rows": rows, "provenance": fam["provenance"], "by_claim": by_id, "tally": tally,
            "calibrated_whole": calibrated_whole,
            "checks_failing": [r["name"] for r in rows if r["checks_failed"]],
            "none": [i for i, who in by_id.items() if not who and i not in never],
            "comparable": comparable, "never_comparable": sorted(never),
            "values": _family_values(fam, KEY_HELDOUT)}


#: the held-out claims whose every scenario's value, CI and verdict the article tabulates (issue 49)
KEY_HELDOUT = ("S_tau_a_dl0", "S_tau_b_dl0", "S_circle_mean_psi_b", "S_psic_sd_dl0")


def _family_values(fam: dict, ids) -> list[dict]:
    """Per family scenario: its reading (dt in it) and, for each claim of ``ids``, value, CI and verdict."""
    out = []
    for name, s in sorted(fam["scenarios"].items(), key=lambda kv: kv[1]["group"]):
        by = {c["id"]: c for c in s["claims"]}
        cells = {}
        for i in ids:
            c = by.get(i)
            num = {k: _float(c.get(k)) if c else None for k in ("value", "ci_low", "ci_high")}
            cells[i] = dict(num, verdict=c.get("verdict") if c else "missing")
        out.append({"name": name, "describe": s["describe"], "cells": cells})
    return out


def _float(x):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def family_calibration(rec: dict | None) -> dict | None:
    """Which families of the search calibrate (issue 49): every family with the readings evaluated and
    calibrated (summed over the screenings), those with none, and per step size the stay-end rules
    under which some family calibrates and those under which none does (the family's group reads
    '<step> step, <sampling> sampling, <exit rule>').  None without a record."""
    if not rec or not rec.get("families"):
        return None
    rows, by_step, sliding = [], {}, {}
    for f in rec["families"]:
        cal = sum(f["calibrated"].values())
        rows.append({"group": f["group"], "evaluated": f["evaluated"], "calibrated": cal})
        parts = [p.strip() for p in f["group"].split(",")]
        if len(parts) == 3:
            step, exit_rule = parts[0], parts[2]
            by_step.setdefault(step, {}).setdefault(exit_rule, 0)
            by_step[step][exit_rule] += cal
            if cal:  # the head-sliding realisations of the step's calibrated readings
                sliding.setdefault(step, set()).update(f.get("sliding") or [])
    never = [r["group"] for r in rows if r["calibrated"] == 0]
    steps = {s: {"calibrating": sorted(e for e, n in ex.items() if n),
                 "never": sorted(e for e, n in ex.items() if not n),
                 "sliding": sorted(sliding.get(s, ()))} for s, ex in by_step.items()}
    return {"rows": rows, "never": never, "steps": steps,
            "calibrating": sum(1 for r in rows if r["calibrated"]), "families": len(rows)}


def _g(x) -> str:
    """A number in an abstract's sentence: 3 significant digits, an integer as an integer; '-' where missing."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    x = float(x)
    return str(int(x)) if x.is_integer() and abs(x) < 1e6 else f"{x:.3g}"


def _ci(c: dict) -> str:
    lo, hi = c.get("ci_low"), c.get("ci_high")
    return f"{_g(c['value'])} [{_g(lo)}, {_g(hi)}]" if lo is not None and hi is not None else _g(c["value"])


def _step_of(group: str) -> str:
    return group.split(",")[0].strip()


def abstract(headline: dict, claims: dict, model: dict, fc: dict | None, fam: dict | None, questions: list[dict],
             rec: dict | None, forms: dict | None = None) -> list[str]:
    """The finding in at most 8 sentences (issue 49), each chosen by a rule from the build (``headline``,
    ``claims``: scorecard rows by id with float value, ci_low, ci_high, paper, tol; ``model``: the model
    section) and the readings record (``fc``: :func:`family_calibration`; ``fam``: :func:`family_scenarios`;
    ``rec``; ``forms``: the reproduced results by what their comparison tests, replicate.scorecard.reproduced_forms),
    so another build writes another abstract that is still true.  No number is typed here."""
    out = []
    t13, pe = claims.get("S_tau_pe13"), claims.get("S_pe_at_37s")
    if t13 and t13.get("value") is not None and pe:
        dt = model["dt_s"]
        s = (f"The model as the paper states it, at our step dt = {_g(dt)} s (v_r dt = "
             f"{_g(model['v_r_mm_s'] * dt / model['l_r_mm'])} l_r) under the default analysis, gives a mean corner "
             f"trapping time <tau> at the paper's Pe {_g(pe['paper'])} of {_ci(t13)} s against its "
             f"{_g(t13['paper'])} +- "
             f"{_g(t13['tol'])} s")
        if t13["verdict"] == "not reproduced" and t13["value"] < t13["paper"]:
            s += f", about {_g(round(t13['paper'] / t13['value'], 1))} times shorter"
        if pe.get("value") is not None:
            s += f"; <tau> reaches {_g(t13['paper'])} s at Pe {_ci(pe)}, not at Pe ~ {_g(pe['paper'])}"
        out.append(s + ".")
    sim = headline["simulation"]
    out.append(f"Of the paper's {sum(sim.values()) - sim['not comparable']} simulation results with a number "
               f"(a mirror twin once), this default reproduces {sim['reproduced']}"
               + (f" ({', '.join(f'{n} {f}' for f, n in forms.items())})" if forms else "")
               + f", {sim['inconclusive']} are inconclusive and {sim['not reproduced']} are not reproduced.")
    if fc:
        s = (f"Of the {fc['families']} families of readings the search evaluated (step size, sampling, what ends a "
             f"stay), {fc['calibrating']} hold readings its screenings call calibrated (a calibration score, the sum "
             "of z^2 over the two calibration claims, at most its threshold)")
        fine = fc["steps"].get("fine step")
        if fine and fine["never"]:
            slid = f" and {' or '.join(fine['sliding'])}" if fine.get("sliding") else ""
            s += (f"; at a fine step only with a {' or a '.join(fine['calibrating']) or 'none'}{slid}, never with "
                  f"{' or a '.join(fine['never'])}")
        out.append(s + ": calibration alone does not identify the authors' protocol.")
    if fam and fam.get("rows"):
        by: dict = {}
        for r in fam["rows"]:
            b = by.setdefault(_step_of(r["group"]), [])
            b.append(r["reproduced"])
        held = fam["rows"][0]["held"] - fam["rows"][0]["not_comparable"]
        n = len(fam["rows"])
        parts = [(f"{_g(min(v))}-{_g(max(v))}" if min(v) != max(v) else _g(v[0])) + f" at a {k}"
                 for k, v in sorted(by.items())]
        out.append(f"Built whole, the {n} family representatives (one such reading per family; "
                   f"{len(fam.get('calibrated_whole', []))} of them reproduce both calibration claims in their whole "
                   f"build, and {len(fam.get('checks_failing', []))} fail one of the model's own checks) each "
                   f"reproduce, of the {held} held-out simulation results with a number, " + ", ".join(parts) + ".")
        if fam.get("none"):
            t = fam["tally"]
            items = [f"{i} ({t[i]['inconclusive']} inconclusive, {t[i]['not reproduced']} not reproduced)"
                     for i in fam["none"]]
            out.append("No family scenario reproduces " + ", ".join(items) + ".")
    if questions:
        open_ = [q["choice"] for q in questions if not (q.get("declared") or {}).get("stated")]
        stated = [q["choice"] for q in questions if (q.get("declared") or {}).get("stated")]
        who = f"{len(open_)} choice{'s' if len(open_) != 1 else ''} the paper leaves open ({'; '.join(open_)})"
        if stated:
            who += (f" and {len(stated)} value{'s' if len(stated) != 1 else ''} it states ({'; '.join(stated)}) "
                    "whose use it does not describe")
        out.append(f"What to ask the authors: {who} each move one of its claims beyond the claim's tolerance in the "
                   "sensitivity study, the effect's whole 95 % CI outside it.")
    if rec is not None and "refinement" not in (rec.get("stages") or []):
        out.append("The readings conclusions rest on the search's screenings and one whole build per family: its "
                   "refinement, which evaluates the held-out claims on every calibrated reading, has not been run.")
    return out[:8]
