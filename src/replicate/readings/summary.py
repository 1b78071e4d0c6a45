"""What the readings search found, written from its tables by code (never by hand).

Every statement carries its evidence: how many readings it rests on, and whether it holds in each
independent screening (fresh random streams): a headline the screenings disagree on is marked
**unstable**.  A statement "no reading with X calibrates" is printed only when every combination
with X was evaluated, in every screening (:func:`value_statements` checks the counts against the
design, :func:`replicate.readings.cells` and the grids, and says "not evaluated in full" otherwise).

Groups (:func:`group_of`): calibrated readings named by the classes of the choices they share, the
step (v_r dt / l_r below 0.01, below 0.1, or at least 0.1, where the discretisation starts to act),
the sampling (every frame, or coarser) and the end of a stay (any exit, a minimum exit below 5 s, or
of 5 s and more).
"""
from __future__ import annotations

import csv
import io
import math
from types import SimpleNamespace

from .. import readings
from .design import LATER_DIMS
from .rows import Refined, Screened

#: classes of v_r dt / l_r (upper bounds; the last open): the step's size against the rod
STEP_CLASSES = ((0.01, "fine step"), (0.0999, "moderate step"), (math.inf, "coarse step"))
LONG_EXIT_S = 5.0


def step_class(cfg: dict, dt: float) -> str:
    x = cfg["model"]["v_r_mm_s"] * dt / cfg["model"]["l_r_mm"]
    return next(name for bound, name in STEP_CLASSES if x < bound)


def group_of(cfg: dict, row: Screened | Refined) -> str:
    a = row.analysis
    sampling = (
        "every-frame sampling" if abs(a["sample_interval_s"] - row.record_interval_s) < 1e-9 else "coarser sampling"
    )
    end = (
        "any exit"
        if a["merged_exits"] == 0
        else ("short minimum exit" if a["min_exit_s"] < LONG_EXIT_S else "long minimum exit")
    )
    return f"{step_class(cfg, row.cell['dt_s'])}, {sampling}, {end}"


def wall_label(cell: dict) -> str:
    """The wall rule, its corner normal under the literal rule, and the realisation where not exact."""
    w = cell["wall_rule"] if cell["wall_rule"] != "zero_normal" else f"zero_normal/{cell['corner_normal']}"
    return w + ("/single" if cell.get("head_rule_realisation", "exact") != "exact" else "")


def _fmt(m: dict | None, digits: int = 3) -> str:
    if not m or m.get("value") is None:
        return "n/a"
    se = m.get("se")
    return f"{m['value']:.{digits}g} +- {se:.2g}" if se is not None else f"{m['value']:.{digits}g}"


def by_screening(screened: list[Screened]) -> dict:
    out: dict = {}
    for r in screened:
        out.setdefault(r.screening, []).append(r)
    return dict(sorted(out.items()))


def _values(cfg: dict) -> list[tuple[str, object, callable]]:
    """(dimension label, value, test on a screened row and one of its stands_for entries)."""
    sim = cfg["readings"]["simulation"]
    out = [("dt (s)", v, lambda r, s, v=v: r.cell["dt_s"] == v) for v in sim["dt_s"]]
    out += [("sliding", v, lambda r, s, v=v: r.cell["sliding"] == v) for v in sim["sliding"]]
    walls = sorted({wall_label(c) for c in readings.cells(cfg)})
    out += [("wall rule", v, lambda r, s, v=v: wall_label(r.cell) == v) for v in walls]
    return out + readings.SPACE.values(cfg)


def _expected(cfg: dict, test) -> int:
    """How many grid combinations (before merging) have the property: enumerated from the design."""
    probes = list(readings.SPACE.probes(cfg))
    return sum(bool(test(SimpleNamespace(cell=cell, analysis=a), s)) for cell in readings.cells(cfg) for a, s in probes)


def value_statements(cfg: dict, screened: list[Screened]) -> list[dict]:
    """For every value of every choice: combinations evaluated and calibrated, per screening, and the
    statement they support."""
    rc = cfg["readings"]
    per = by_screening(screened)
    out = []
    for dim, v, test in _values(cfg):
        exp = _expected(cfg, test)
        ev, cal = {}, {}
        for k, rows in per.items():
            ev[k] = sum(test(r, s) for r in rows for s in r.stands_for)
            cal[k] = sum(
                test(r, s) for r in rows if r.calibration <= rc["calibrated_score"] for s in r.stands_for
            )
        full = all(ev[k] == exp for k in per) and len(per) == rc["screening"]["repeats"]
        label = f"{dim} = {v}"
        if not full:
            text = f"not evaluated in full ({', '.join(f'{ev[k]} of {exp}' for k in per)}): no statement"
        elif all(c == 0 for c in cal.values()):
            text = f"no reading with {label} calibrates ({exp} combinations evaluated in each of {len(per)} screenings)"
        elif all(c > 0 for c in cal.values()):
            counts, reps = " and ".join(f"{cal[k]}" for k in per), ", ".join(str(k + 1) for k in per)
            text = f"calibrates in {counts} of {exp} combinations (screenings {reps})"
        else:
            text = (
                "**unstable**: calibrates in "
                + ", ".join(f"{cal[k]} (screening {k + 1})" for k in per)
                + f" of {exp} combinations"
            )
        out.append(
            {
                "dimension": dim,
                "value": v,
                "expected": exp,
                "evaluated": ev,
                "calibrated": cal,
                "full": full,
                "statement": text,
            }
        )
    return out


def groups(cfg: dict, screened: list[Screened]) -> list[dict]:
    """The readings grouped by the classes of their choices (every group of the design, also those
    of which none calibrates), with the calibrated ones per screening."""
    rc = cfg["readings"]
    per = by_screening(screened)
    keyed = {
        k: {readings.reading_key(r): r for r in rows if r.calibration <= rc["calibrated_score"]}
        for k, rows in per.items()
    }
    evaluated: dict = {}
    for rows in per.values():
        for r in rows:
            evaluated.setdefault(group_of(cfg, r), set()).add(readings.reading_key(r))
    out = []
    for g in sorted(evaluated):
        cal = {k: [r for r in keyed[k].values() if group_of(cfg, r) == g] for k in per}
        both = set.intersection(*[{readings.reading_key(r) for r in v} for v in cal.values()]) if cal else set()
        members = [r for v in cal.values() for r in v]
        out.append(
            {
                "group": g,
                "evaluated": len(evaluated[g]),
                "calibrated": {k: len(v) for k, v in cal.items()},
                "stable": len(both),
                "dt": sorted({r.cell["dt_s"] for r in members}),
                "sliding": sorted({r.cell["sliding"] for r in members}),
                "wall": sorted({wall_label(r.cell) for r in members}),
                "sampling": sorted({round(r.analysis["sample_interval_s"], 6) for r in members}),
                "min_exit": sorted({r.analysis["min_exit_s"] for r in members}),
                "d_c": sorted({r.analysis["d_c_mm"] for r in members}),
            }
        )
    return out


def pareto(rows: list[Refined]) -> list[Refined]:
    """The refined readings no other beats on both the calibration (screening) and the validation
    (refinement) sum of z^2."""
    front, best = [], math.inf
    # sorted by calibration (then validation): a reading is on the front when its validation is below
    # every one before it (equal pairs: the first only)
    for r in sorted(rows, key=lambda r: (r.calibration_score, r.validation)):
        if r.validation < best:
            front.append(r)
            best = r.validation
    return front


def heldout(cfg: dict, refined: list[Refined], valid: list[dict]) -> list[dict]:
    """For every held-out claim: the groups whose refined readings reproduce it (count of refined
    evaluations reproducing / evaluated), from the readings calibrated in each screening: unstable
    where the screenings' sets of groups differ."""
    reps = range(cfg["readings"]["screening"]["repeats"])
    out = []
    for c in valid:
        by_rep = {}
        for k in reps:
            mine = [r for r in refined if str(k) in r.screenings]
            g: dict = {}
            for r in mine:
                e = g.setdefault(group_of(cfg, r), [0, 0])
                e[1] += 1
                e[0] += r.score["verdicts"].get(c["id"]) == "reproduced"
            by_rep[k] = {name: v for name, v in g.items()}
        sets = [frozenset(n for n, v in g.items() if v[0]) for g in by_rep.values()]
        allg: dict = {}
        for r in refined:
            e = allg.setdefault(group_of(cfg, r), [0, 0])
            e[1] += 1
            e[0] += r.score["verdicts"].get(c["id"]) == "reproduced"
        out.append(
            {
                "claim": c["id"],
                "groups": {n: v for n, v in allg.items() if v[0]},
                "evaluated": sum(v[1] for v in allg.values()),
                "stable": len(set(sets)) <= 1,
            }
        )
    return out


def screening_csv(cfg: dict, screened: list[Screened], calib: list[dict]) -> str:
    thr, main = cfg["readings"]["calibrated_score"], f"{cfg['readings']['runs']['Pe_main']:g}"
    buf = io.StringIO()
    w = csv.writer(buf)
    ids = [c["id"] for c in calib]
    w.writerow(
        [
            "screening",
            *readings.CELL_DIMS,
            "record_interval_s",
            *readings.SPACE.columns,
            "stands_for",
            "calibration",
            "calibrated",
            "tau_pe13",
            "tau_pe13_se",
            "rel_se_tau_pe13",
            "n_stays_pe13",
            "n_long_pe13",
            "rod_s_pe13",
            "topup_lanes",
            "rel_se_tau_pe13_first_stage",
            "pe_at_37s",
            "pe_at_37s_se",
        ]
        + [f"z[{i}]" for i in ids]
    )
    for r in sorted(screened, key=lambda r: (r.screening, readings.reading_key(r))):
        c, a = r.cell, r.analysis
        t13 = r.tau_of_pe.get(main) or {}
        p = r.pe37 or {}
        sf = "; ".join(", ".join(f"{g} {v}" for g, v in s.items()) for s in r.stands_for)
        w.writerow(
            [
                r.screening + 1,
                *(c.get(d, LATER_DIMS.get(d)) for d in readings.CELL_DIMS),
                r.record_interval_s,
                *(a[k] for k in readings.SPACE.columns),
                sf,
                r.calibration,
                r.calibration <= thr,
                t13.get("value"),
                t13.get("se"),
                r.rel_se_main,
                r.n_stays_main,
                r.n_long_main,
                r.rod_s_main,
                r.topup_lanes,
                r.rel_se_main if r.rel_se_main_first is None else r.rel_se_main_first,
                p.get("value"),
                p.get("se"),
            ]
            + [r.score["z"].get(i, "") for i in ids]
        )
    return buf.getvalue()


def _span(values) -> str:
    """'a to b' of some numbers, or 'a' where they are all one."""
    v = sorted(values)
    return f"{v[0]:g}" if v[0] == v[-1] else f"{v[0]:g} to {v[-1]:g}"


def refined_csv(refined: list[Refined], valid: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    ids = [c["id"] for c in valid]
    w.writerow(
        [
            *readings.CELL_DIMS,
            *readings.SPACE.columns,
            "dl_variant",
            "tau_fit",
            "psi_fit",
            "calibrated_in_screenings",
            "calibration",
            "validation",
            "lanes",
            "n_long_Dl0",
            "n_long_Dl3.6",
            "rel_se_tau_b_Dl0",
            "rel_se_tau_b_Dl3.6",
            "statistics_met",
            "round",
        ]
        + [f"z[{i}]" for i in ids]
        + [f"verdict[{i}]" for i in ids]
    )
    for r in refined:
        c, a = r.cell, r.analysis
        w.writerow(
            [
                *(c.get(d, LATER_DIMS.get(d)) for d in readings.CELL_DIMS),
                *(a[k] for k in readings.SPACE.columns),
                r.dl,
                r.tau_fit,
                r.psi_fit,
                " ".join(str(int(k) + 1) for k in sorted(r.screenings)),
                r.calibration_score,
                r.validation,
                r.lanes,
                r.n_long["Dl0"],
                r.n_long["Dl3.6"],
                r.rel_se_tau_b["Dl0"],
                r.rel_se_tau_b["Dl3.6"],
                r.statistics_met,
                r.round,
            ]
            + [r.score["z"].get(i, "") for i in ids]
            + [r.score["verdicts"].get(i, "") for i in ids]
        )
    return buf.getvalue()


def describe_reading(cfg: dict, r: Screened | Refined) -> str:
    c, a = r.cell, r.analysis
    end = "any exit" if a["merged_exits"] == 0 else f"minimum exit {a['min_exit_s']:g} s"
    return (
        f"dt {c['dt_s']:g} s ({cfg['model']['v_r_mm_s'] * c['dt_s'] / cfg['model']['l_r_mm']:.2g} l_r/v_r), "
        f"{c['sliding']}, {wall_label(c)}, "
        f"sampling {a['sample_interval_s']:.4g} s, {end}, d_c {a['d_c_mm']:g} mm"
    )


def _search_lines(cfg: dict, per: dict, calib: list[dict], timing) -> list[str]:
    """The summary's first section: the space, the merging convention, the screenings and their se."""
    rc = cfg["readings"]
    an, sc = rc["analysis"], rc["screening"]
    dims = ", ".join(f"{d} {rc['simulation'][d]}" for d in readings.CELL_DIMS
                     if d not in ("corner_normal", "head_rule_realisation"))
    lines = [
        "# Which reading of the paper reproduces the paper?",
        "",
        "Written by code from results/readings/table.csv (screenings) and refined.csv (refinement); "
        "every count below is of evaluated readings.",
        "",
        "## The search",
        "",
        "- **Space, in full** (no sampling of it): "
        f"{len(readings.cells(cfg))} simulation cells "
        f"(every combination of {dims}; the corner normal under the literal wall rule only, "
        "the head rule's realisation under it at coarse steps, v_r dt >= 0.1 l_r, for slide_excess and slide_all), "
        "each analysed with every combination of "
        + ", ".join(f"{f.label} {an[f.grid]}" for f in readings.SPACE.gridded)
        + f": {readings.combinations(cfg)} combinations.",
        "- **The same computation once**: a sampling interval is rounded up to whole frames; "
        "an exit lasts a whole number k >= 1 of sampling intervals "
        "(from its first sample outside the corner to the first back in), "
        "so a minimum exit m merges the exits with k x interval < m, "
        "and minimum exits that merge the same lengths are one computation (m <= one interval: any exit). "
        f"Distinct readings per screening: {len(per.get(0, []))}.",
        f"- **Screenings**: {len(per)} independent ones (fresh random streams), "
        f"each run {sc['lanes']} rods x {sc['shard_duration_s']:g} s "
        f"(burn-in {cfg['analysis']['burn_in_s']:g} s dropped); Pe sweep {rc['runs']['Pe']}.",
        "- **Calibrated**: "
        f"calibration sum of z^2 <= {rc['calibrated_score']:g} over {', '.join(c['id'] for c in calib)} "
        "(pre-registered).",
        "- The D_l run's choices (length bounds, D_t rule) and the fit methods do not enter the calibration claims: "
        "they are evaluated, every combination, for every calibrated reading in the refinement.",
    ]
    pe = f"{rc['runs']['Pe_main']:g}"
    for k, rows in per.items():
        rel = sorted(r.rel_se_main for r in rows)
        over = sum(x > sc["max_rel_se"] for x in rel)
        up = [r for r in rows if r.topup_lanes]
        top = (
            f"{len(up)} readings of {len({r.cell_name for r in up})} cells were above it "
            f"after the first {sc['lanes']} rods "
            f"and were evaluated again with {_span(r.topup_lanes for r in up)} more rods at Pe {pe} "
            "(fresh streams); "
            if up
            else "no reading was above it after the first stage; "
        )
        weak = " (table.csv, rel_se_tau_pe13: their calibration verdicts are less certain)" if over else ""
        lines.append(
            f"- Screening {k + 1}: se(<tau>)/<tau> at Pe {pe} asked for every reading: at most {sc['max_rel_se']:.0%}; "
            f"{top}now median {rel[len(rel) // 2]:.1%}, largest {rel[-1]:.1%}, "
            f"{over} of {len(rel)} readings above {sc['max_rel_se']:.0%}{weak}."
        )
    if timing:
        lines.append(f"- Cost: {timing}")
    return lines


def _calibration_lines(cfg: dict, screened: list[Screened], per: dict) -> tuple[list[str], Screened | None]:
    """Which readings calibrate: counts, groups, every value of every choice, the best reading."""
    thr = cfg["readings"]["calibrated_score"]
    cal = {k: [r for r in rows if r.calibration <= thr] for k, rows in per.items()}
    keys = {k: {readings.reading_key(r) for r in v} for k, v in cal.items()}
    both = set.intersection(*keys.values()) if keys else set()
    counts = ", ".join(f"Screening {k + 1}: {len(v)} of {len(per[k])} readings calibrate" for k, v in cal.items())
    lines = [
        "",
        "## Which readings calibrate",
        "",
        f"{counts}; {len(both)} in every screening (stable), "
        f"{len(set.union(*keys.values())) if keys else 0} in any (all refined).",
        "",
        "### Groups (the choices they share)",
        "",
        "Every group of the design; the choices listed are those of its calibrated readings.",
        "",
        "| group | calibrated, per screening | in every screening | readings evaluated | dt (s) | sliding | "
        "wall rule | sampling (s) | minimum exit (s) | d_c (mm) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    grp = groups(cfg, screened)
    for g in grp:
        if not any(g["calibrated"].values()):
            lines.append(f"| {g['group']} | none in any screening | 0 | {g['evaluated']} | | | | | | |")
            continue
        nums = " | ".join(", ".join(f"{x:g}" for x in g[k]) for k in ("sampling", "min_exit", "d_c"))
        lines.append(
            f"| {g['group']} | {' / '.join(str(g['calibrated'][k]) for k in per)} | {g['stable']} | {g['evaluated']} | "
            f"{', '.join(f'{x:g}' for x in g['dt'])} | {', '.join(g['sliding'])} | {', '.join(g['wall'])} | {nums} |"
        )
    if not grp:
        lines.append("| none | | | | | | | | | |")
    lines += ["", "### Every value of every choice", "",
              "Evidence: the combinations with that value (before merging), evaluated in each screening.", "",
              "| choice | value | statement |", "|---|---|---|"]
    for s in value_statements(cfg, screened):
        lines.append(f"| {s['dimension']} | {s['value']} | {s['statement']} |")
    best = min(per.get(0, []), key=lambda r: (r.calibration, readings.reading_key(r)), default=None)
    lines += ["", "### The best reading by calibration (pre-registered: lowest calibration sum of z^2 in screening 1)",
              ""]
    if best is not None:
        key = readings.reading_key(best)
        others = {k: next((r for r in rows if readings.reading_key(r) == key), None) for k, rows in per.items() if k}
        again = "; ".join(
            f"screening {k + 1}: {o.calibration:.3g}"
            + (" (calibrated)" if o.calibration <= thr else " (**not calibrated: unstable**)")
            for k, o in others.items()
            if o
        )
        lines += [
            f"{describe_reading(cfg, best)}: calibration sum {best.calibration:.3g}; "
            f"<tau>(Pe 13) = {_fmt(best.tau_of_pe.get('13'))} s, Pe at 37 s = {_fmt(best.pe37)}; group: "
            f"{group_of(cfg, best)}. Again: {again or 'no other screening'}.",
            "",
            "With this many readings some calibrate by chance: the groups above, stable across screenings, "
            "say more than the single lowest score.",
        ]
    return lines, best


def _heldout_lines(cfg: dict, refined: list[Refined], valid: list[dict]) -> list[str]:
    """The held-out claims on the refined runs: statistics, groups per claim, Pareto front, what
    nothing reconciles."""
    rc = cfg["readings"]
    lines = ["", "## Held-out claims (refined runs only)", ""]
    if not refined:
        return lines + ["No reading calibrates in any screening: nothing was refined, no held-out claim was evaluated."]
    met = sum(r.statistics_met for r in refined)
    second = sorted({r.cell_name for r in refined if r.round == 2})
    n_fits = math.prod(len(rc["analysis"][f]) for f in readings.FITS)
    weak = "." if met == len(refined) else (
        " (the others are listed in refined.csv, statistics_met = False: their verdicts on tau_b are weak).")
    rounds = (f" {len(second)} cells were short after the first round and were given a second round of rods "
              "(fresh streams; their evaluations rest on both rounds)."
              if second else " No cell needed a second round.")
    lines += [
        f"{len(refined)} refined evaluations "
        f"({len({readings.reading_key(r) for r in refined})} calibrated readings "
        f"x {len(readings.dl_variants(cfg))} D_l variants x {n_fits} fit methods); "
        f"tau_b rests on >= {rc['refine']['min_long_stays']} long stays "
        f"or se(tau_b) <= {rc['refine']['max_rel_se_tau_b']:.0%} at D_l = 0 and with D_l "
        f"in {met} of them{weak}{rounds}",
        "",
        "| claim | reproduced by (group: reproducing / evaluated) | stable across screenings |",
        "|---|---|---|",
    ]
    for h in heldout(cfg, refined, valid):
        total = sum(v[0] for v in h["groups"].values())
        g = (
            f"{total} of {h['evaluated']} evaluations, {len(h['groups'])} groups: "
            + "; ".join(f"{n}: {v[0]} / {v[1]}" for n, v in sorted(h["groups"].items()))
            if h["groups"]
            else f"none ({h['evaluated']} evaluated)"
        )
        lines.append(f"| {h['claim']} | {g} | {'yes' if h['stable'] else '**unstable**'} |")
    lines += [
        "",
        "### Calibration against validation: the Pareto front",
        "",
        "Refined readings no other beats on both sums of z^2 "
        "(calibration from the screening, validation from the refinement).",
        "",
        "| reading | D_l variant | fits | calibration | validation | held-out reproduced |",
        "|---|---|---|---|---|---|",
    ]
    for r in pareto(refined)[:25]:
        ok = sum(v == "reproduced" for v in r.score["verdicts"].values())
        lines.append(
            f"| {describe_reading(cfg, r)} | {r.dl} | {r.tau_fit}, {r.psi_fit} | "
            f"{r.calibration_score:.3g} | {r.validation:.3g} | {ok} of {len(valid)} |"
        )
    never = [c["id"] for c in valid if not any(r.score["verdicts"].get(c["id"]) == "reproduced" for r in refined)]
    return lines + [
        "",
        "## What nothing reconciles",
        "",
        (
            f"No calibrated reading reproduces {', '.join(never)} ({len(refined)} refined evaluations)."
            if never
            else "Every held-out claim is reproduced by some calibrated reading (not necessarily the same one)."
        ),
    ]


def markdown(
    cfg: dict, screened: list[Screened], refined: list[Refined], timing: dict | None = None
) -> tuple[str, Screened | None]:
    """The summary page, and the best reading by calibration (pre-registered: the lowest calibration
    sum of z^2 in screening 1) as a row (None if nothing was screened)."""
    calib, valid = readings.claims(cfg["readings"])
    per = by_screening(screened)
    cal_lines, best = _calibration_lines(cfg, screened, per)
    lines = _search_lines(cfg, per, calib, timing) + cal_lines + _heldout_lines(cfg, refined, valid)
    return "\n".join(lines) + "\n", best

