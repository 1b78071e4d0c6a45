"""The refinement: every calibrated reading's cell re-run with fresh streams (:func:`refinement_plan`),
its held-out claims with every fit method and D_l variant (:func:`refine`), and a second round
for the cells short of the statistics (:func:`refine_more_plan`).
"""
from __future__ import annotations

import itertools
import math

from .. import analysis, evaluation
from ..figures import fig9
from .design import (
    FITS,
    REFINE_PREFIX,
    SPACE,
    cell_name,
    claims,
    dl_name,
    dl_variants,
    metric_numbers,
    model_of,
    reading_key,
    record_interval,
    run_spec,
    score,
    square_and_circle,
)
from .rows import Refined, Screened
from .screening import extra_lanes


def calibrated(rows: list[Screened], rc: dict) -> list[Screened]:
    return [r for r in rows if r.calibration <= rc["calibrated_score"]]


def refinement_plan(cfg: dict, screened: list[Screened]) -> list[dict]:
    """The refinement's cells: every cell with a reading calibrated in any screening, its readings
    (the union over screenings, each with the screenings it calibrated in) and its runs.

    Rods: enough that tau_b rests on min(refine.min_long_stays, 1 / refine.max_rel_se_tau_b^2) stays
    >= tau_split_s, times refine.safety, from the screening's rate of such stays at Pe_main (the
    lowest over the cell's calibrated readings; the D_l runs are assumed to have the same rate: the
    paper finds <tau> unchanged by length fluctuations), within [min_lanes, max_lanes]."""
    rc = cfg["readings"]
    ref = rc["refine"]
    by_key: dict = {}
    for r in calibrated(screened, rc):
        k = reading_key(r)
        e = by_key.setdefault(
            k,
            {
                "cell": r.cell,
                "cell_name": r.cell_name,
                "analysis": r.analysis,
                "stands_for": r.stands_for,
                "record_interval_s": r.record_interval_s,
                "screenings": {},
            },
        )
        e["screenings"][str(r.screening)] = {
            "calibration": r.calibration,
            "z": r.score["z"],
            "long_rate_main": r.long_rate_main,
            "tau13": r.tau_of_pe[f"{rc['runs']['Pe_main']:g}"],
            "pe37": r.pe37,
        }
    need = min(ref["min_long_stays"], math.ceil(1.0 / ref["max_rel_se_tau_b"] ** 2)) * ref["safety"]
    burn = cfg["analysis"]["burn_in_s"]
    per_rod = ref["shard_duration_s"] - burn
    plans: dict = {}
    for k, e in sorted(by_key.items(), key=lambda kv: kv[0]):
        p = plans.setdefault(
            e["cell_name"], {"cell": e["cell"], "cell_name": e["cell_name"], "readings": [], "lanes": ref["min_lanes"]}
        )
        rate = min(s["long_rate_main"] for s in e["screenings"].values())
        lanes = ref["max_lanes"] if rate <= 0 else math.ceil(need / (rate * per_rod))
        p["lanes"] = int(min(ref["max_lanes"], max(p["lanes"], lanes)))
        p["readings"].append(e)
    out = []
    for p in plans.values():
        p["runs"] = refinement_runs(cfg, p["cell"], p["lanes"])
        out.append(p)
    return out


def refinement_runs(cfg: dict, cell: dict, lanes: int, prefix: str = None, circle: bool = True) -> dict:
    """Roles and specs of a refined cell's runs: Pe_main in the square (rigid), one D_l run per D_l
    variant, the circle (fresh streams: named with the refinement's prefix, or ``prefix``)."""
    rc = cfg["readings"]
    r, ref = rc["runs"], rc["refine"]
    rec = record_interval(cell["dt_s"], r["frames_s"])
    sq, circ = square_and_circle(cfg)
    base = f"{prefix or REFINE_PREFIX}-{cell_name(cfg, cell)}"
    dur = ref["shard_duration_s"]
    specs = {}
    main = f"{base}-main"
    frames = dict(duration_s=dur, record_interval_s=rec)
    specs[main] = run_spec(cfg, name=main, chamber=sq, Pe=r["Pe_main"], model=model_of(cfg, cell),
                           length_fluctuations=False, lanes=lanes, **frames)
    dl = {}
    for v in dl_variants(cfg):
        n = f"{base}-dl-{dl_name(v)}"
        specs[n] = run_spec(cfg, name=n, chamber=sq, Pe=r["Pe_main"], model=model_of(cfg, cell, v),
                            length_fluctuations=True, lanes=lanes, **frames)
        dl[dl_name(v)] = n
    roles = {"main": main, "dl": dl}
    if circle:
        roles["circle"] = f"{base}-circle"
        specs[roles["circle"]] = run_spec(
            cfg,
            name=roles["circle"],
            chamber=circ,
            Pe=r["circle_Pe"],
            model=model_of(cfg, cell),
            v_r=r["circle_v_r_mm_s"],
            length_fluctuations=False,
            lanes=max(4, lanes // 4),
            **frames,
        )
    return {"roles": roles, "specs": specs}


#: run names of the refinement's second round
REFINE2_PREFIX = "rf2"


def short_factor(row: Refined, ref: dict) -> float:
    """How many times the rods a refined evaluation short of the statistics needs, by whichever
    criterion is nearer: min(min_long_stays / long stays, (se(tau_b)/tau_b / max_rel_se_tau_b)^2),
    the worst of D_l = 0 and with D_l (0 where both are met)."""
    f = 0.0
    for tag, n in row.n_long.items():
        rel = row.rel_se_tau_b[tag]
        rel = math.inf if rel is None else rel
        if n >= ref["min_long_stays"] or rel <= ref["max_rel_se_tau_b"]:
            continue
        f = max(f, min(ref["min_long_stays"] / n if n else math.inf, (rel / ref["max_rel_se_tau_b"]) ** 2))
    return f


def refine_more_plan(cfg: dict, plan: list[dict], refined: list[list[Refined]]) -> list[dict]:
    """The refinement's second round: every refined cell (index ``c`` of ``plan``, its first-round
    rows ``refined[c]``) with an evaluation short of the statistics gets more rods for its Pe_main
    and D_l runs, fresh streams, planned from the evaluation furthest short (:func:`short_factor`,
    x refine.safety, at most refine.max_lanes more).  Its readings are then evaluated on both rounds'
    rods together (:func:`refine`; the circle keeps its first-round rods)."""
    ref = cfg["readings"]["refine"]
    out = []
    for c, (p, rows) in enumerate(zip(plan, refined)):
        f = max((short_factor(r, ref) for r in rows if not r.statistics_met), default=0.0)
        if f == 0.0:
            continue
        extra = extra_lanes(p["lanes"], f, ref["safety"], ref["max_lanes"])
        runs = refinement_runs(cfg, p["cell"], extra, prefix=REFINE2_PREFIX, circle=False)
        first = p["runs"]["roles"]
        pairs = {first["main"]: runs["roles"]["main"], **{first["dl"][d]: runs["roles"]["dl"][d] for d in first["dl"]}}
        out.append(
            {
                "c": c,
                "cell_name": p["cell_name"],
                "lanes": p["lanes"],
                "extra_lanes": extra,
                "factor": f,
                "short": sum(not r.statistics_met for r in rows),
                "of": len(rows),
                "runs": runs,
                "adds_to": pairs,
            }
        )
    return out


def refit(m9: dict, tau_fit: str, psi_fit: str) -> dict:
    """Fig. 9's metrics under other fit methods, from one measurement that computed every method
    (tau: ml and loglinear always; psi_c: moments, with lsq always beside it)."""
    out = dict(m9)
    for tag in fig9.TAGS.values():
        out[f"tau_a_{tag}"] = m9[f"tau_a_{tau_fit}_{tag}"]
        out[f"tau_b_{tag}"] = m9[f"tau_b_{tau_fit}_{tag}"]
        if psi_fit == "lsq":
            out[f"psi_c_mean_{tag}"] = m9[f"psi_c_mean_lsq_{tag}"]
            out[f"psi_c_sd_{tag}"] = m9[f"psi_c_sd_lsq_{tag}"]
    return out


def refine(cfg: dict, plan_cell: dict, loaded: dict, log=print) -> list[Refined]:
    """Every calibrated reading of one refined cell, with every fit method and D_l variant: the
    held-out claims on the refined runs (``loaded``: run name -> its shards), and whether tau_b rests
    on the statistics asked for (refine.min_long_stays stays >= tau_split_s, or se(tau_b)/tau_b <=
    refine.max_rel_se_tau_b, at D_l = 0 and with D_l)."""
    rc = cfg["readings"]
    ref = rc["refine"]
    _, valid = claims(rc)
    roles, specs = plan_cell["runs"]["roles"], plan_cell["runs"]["specs"]
    split = cfg["analysis"]["tau_split_s"]
    fit_values = [rc["analysis"][f] for f in FITS]
    model = model_of(cfg, plan_cell["cell"])
    n_fits = math.prod(len(v) for v in fit_values)
    rows = []
    for reading in plan_cell["readings"]:
        params = dict(
            cfg["analysis"],
            **SPACE.protocol(reading["analysis"]),
        )
        # the study's resampling, lighter than the figures'; fitted by one method, refitted by every one (refit)
        an = evaluation.study_analysis(params, tau_fit="ml", psi_fit="moments")
        A = {e: analysis.analyse_experiment(specs[e], loaded[e], params) for e in specs}
        c = roles["circle"]
        m4 = evaluation.circle_claims(model, c, specs[c], A[c])
        for dname, dl_run in roles["dl"].items():
            corners = evaluation.corner_claims(an, model, {"rigid": roles["main"], "fluct": dl_run}, specs,
                                               {"rigid": A[roles["main"]], "fluct": A[dl_run]})
            m9, m8 = corners["fig9"], corners["fig8"]
            n_long = {
                tag: int((A[e]["stay_tau"] >= split).sum()) for tag, e in (("Dl0", roles["main"]), ("Dl3.6", dl_run))
            }
            for tf, pf in itertools.product(*fit_values):
                m = refit(m9, tf, pf)
                s = score({"fig9": {"metrics": m}, "fig8": {"metrics": m8}, "fig4e": {"metrics": m4}}, [], valid)
                rel = {}
                for tag in n_long:
                    tb = m[f"tau_b_{tag}"]
                    rel[tag] = (
                        tb["se"] / tb["value"] if tb and tb.get("value") and tb.get("se") is not None else math.inf
                    )
                enough = all(n_long[t] >= ref["min_long_stays"] or rel[t] <= ref["max_rel_se_tau_b"] for t in n_long)
                rows.append(
                    Refined(
                        cell=plan_cell["cell"],
                        cell_name=plan_cell["cell_name"],
                        analysis=reading["analysis"],
                        record_interval_s=reading["record_interval_s"],
                        stands_for=reading["stands_for"],
                        screenings=reading["screenings"],
                        dl=dname,
                        tau_fit=tf,
                        psi_fit=pf,
                        lanes=plan_cell["lanes"],
                        round=plan_cell.get("round", 1),
                        score=s,
                        validation=s["validation"],
                        n_long=n_long,
                        rel_se_tau_b=rel,
                        statistics_met=enough,
                        numbers={
                            k: metric_numbers(m.get(k))
                            for k in (
                                "tau_a_Dl0",
                                "tau_b_Dl0",
                                "tau_a_Dl3.6",
                                "tau_b_Dl3.6",
                                "psi_c_mean_Dl0",
                                "psi_c_sd_Dl0",
                            )
                        },
                    )
                )
        log(
            f"{plan_cell['cell_name']} {reading['analysis']}: "
            f"best validation {min(x.validation for x in rows[-len(roles['dl']) * n_fits :]):.3g}"
        )
    return rows
