"""Which reading of the paper reproduces the paper?  Every combination of its open choices.

A *reading* fixes every choice the paper leaves open that has a ``search`` grid under ``choices:`` in
config.yaml: the simulation's (time step dt, the head's sliding realisation, what a wall hit removes
and, for the literal rule, the corner's normal; for the D_l run the length bounds and whether D_t
follows l(t)) and the analysis' (sampling interval, what ends a corner stay, the corner radius d_c,
the fit methods).  The space, the score, what counts as calibrated and which claims are held out are
fixed in ``config.yaml`` (``choices:``, ``readings:``) before any search is run.

Design (issue 24): a full factorial, no sampling of the space.

- *Cells* (:func:`cells`): every combination of the simulation choices of the square and the
  circle.  A choice with ``applies`` is a dimension only where that holds (the corner normal under
  the literal wall rule) and keeps its default elsewhere.
- *D_l variants* (:func:`dl_variants`): every combination of the D_l run's own choices.
- *Analyses* (:func:`analysis_grid`): every combination of sampling, stay end and d_c.  The fit
  methods enter held-out claims only and are evaluated for every calibrated reading.

The same computation is evaluated once and listed once (:func:`analysis_grid`, ``stands_for``):
a sampling interval is rounded up to whole frames of the run, so intervals that round alike are one;
an exit lasts a whole number k >= 1 of sampling intervals Delta (from its first sample outside the
corner to the first back in, ``replicate.events``), and a minimum exit m merges the exits with
k Delta < m, so minimum exits with the same number of merged lengths ceil(m / Delta) - 1 are one
computation, and m <= Delta is "any exit".

Stages, each run by the workflow's own rules (workflow/rules/readings.smk; the runs are simulated
by simulate rules into the shared shard cache, ``replicate.scenarios``; no job simulates inside an
analysis):

1. *Screening* (:func:`screening_runs`, :func:`screen`), ``screening.repeats`` times with fresh
   random streams (the run names carry the screening's index): each cell's Pe sweep in the square,
   every distinct analysis of it -> the calibration claims (<tau> at Pe 13 and the Pe at which
   <tau> reaches 37 s, by the same code as Fig. 5), with standard errors, scored by the scorecard's z.
2. *Calibrated*: calibration sum of z^2 <= ``readings.calibrated_score`` (every calibration claim
   within about one z).  The readings calibrated in any screening are refined; stable are those
   calibrated in every screening.
3. *Refinement* (:func:`refinement_plan`, :func:`refine`): every calibrated reading's cell is re-run
   with fresh streams, its Pe-13 run, its D_l runs (every D_l variant) and its circle, with the rods
   its long stays need (planned from the screening's count of stays >= tau_split_s so that tau_b
   rests on enough of them, then checked); every calibrated reading is evaluated there with every
   fit method and D_l variant: the held-out claims, their verdicts from these runs only.
4. The summary (replicate.readings_summary) is written from the tables by code.

Score (:func:`score`): for every claim its z-distance (ours - paper) / sqrt(tolerance^2 + se^2), as
the scorecard computes it; the calibration score is the sum of z^2 (one-sided for an ordering
claim, :func:`discrepancy`) over the calibration claims, the validation score the same over the
held-out claims.
"""
from __future__ import annotations

import itertools
import math

import numpy as np

from . import analysis, events, geometry, paper, scorecard, simio
from .figures import fig4e, fig5, fig8, fig9
from .plan import _model_params

#: the sampling value meaning "every frame of the run"
FRAMES = "frames"
#: the simulation dimensions of a cell, in the order their ``applies`` conditions are read
CELL_DIMS = ("dt_s", "sliding", "wall_rule", "corner_normal")
#: the D_l run's own dimensions
DL_DIMS = ("length_bounds_mm", "dt_follows_length")
#: fit methods (held-out claims only): choice -> the fig9 metric name part of each method
FITS = ("tau_fit", "psi_fit")


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``readings:``: known claim ids, Pe_main in the sweep, runs
    longer than the burn-in, lane bounds in order."""
    rc = cfg["readings"]
    msgs = []
    ids = {c["id"] for c in paper.load()["claims"]}
    for key in ("calibration", "validation"):
        for i in rc[key]:
            if i not in ids:
                msgs.append(f"config key readings.{key}: got {i!r}, allowed: a claim id of workflow/paper_values.yaml")
    r = rc["runs"]
    if r["Pe_main"] not in r["Pe"]:
        msgs.append(f"config key readings.runs.Pe_main: got {r['Pe_main']!r}, allowed: one of readings.runs.Pe {r['Pe']}")
    # durations are rounded up to whole frames and sampling intervals to whole frames
    # (whole_frames, record_interval), and the burn-in ends at the first frame at or after it:
    # what is left to check is that a run outlasts it
    burn = cfg["analysis"]["burn_in_s"]
    for sec in ("screening", "refine"):
        if rc[sec]["shard_duration_s"] <= burn:
            msgs.append(f"config key readings.{sec}.shard_duration_s: got {rc[sec]['shard_duration_s']!r}, allowed: longer than "
                        f"analysis.burn_in_s={burn}")
    if rc["refine"]["min_lanes"] > rc["refine"]["max_lanes"]:
        msgs.append(f"config key readings.refine.min_lanes: got {rc['refine']['min_lanes']!r}, allowed: at most readings.refine.max_lanes="
                    f"{rc['refine']['max_lanes']}")
    return msgs


def _get_key(cfg: dict, key: str):
    node = cfg
    for part in key.split("."):
        node = node[part]
    return node


def cells(cfg: dict) -> list[dict]:
    """Every combination of the cell dimensions' grids (``readings.simulation``), a choice with
    ``applies`` only where its condition holds (else at its default)."""
    sim, ch = cfg["readings"]["simulation"], cfg["choices"]
    key_dim = {ch[d]["key"]: d for d in CELL_DIMS}
    out = [{}]
    for d in CELL_DIMS:
        cond = ch[d].get("applies") or {}
        grown = []
        for cell in out:
            ok = all(cell.get(key_dim.get(k), _get_key(cfg, k)) == v for k, v in cond.items())
            for v in (sim[d] if ok else [_get_key(cfg, ch[d]["key"])]):
                grown.append({**cell, d: v})
        out = grown
    return out


def dl_variants(cfg: dict) -> list[dict]:
    sim = cfg["readings"]["simulation"]
    return [{"length_bounds": [float(b[0]), float(b[1])], "dt_follows_length": bool(f)}
            for b, f in itertools.product(sim["length_bounds_mm"], sim["dt_follows_length"])]


def cell_name(cfg: dict, cell: dict) -> str:
    """A short name (part of the run names, so of their random streams): dt, sliding, wall rule and
    the corner normal where it is not the default."""
    name = f"dt{cell['dt_s']:g}-{cell['sliding']}-{cell['wall_rule']}"
    if cell["corner_normal"] != cfg["model"]["corner_normal"]:
        name += f"-{cell['corner_normal']}"
    return name


def dl_name(v: dict) -> str:
    lo, hi = v["length_bounds"]
    return f"l{lo:g}-{hi:g}" + ("-dtl" if v["dt_follows_length"] else "")


def model_of(cfg: dict, cell: dict, dl: dict | None = None) -> dict:
    """The model section of a cell (and D_l variant): the config's, with the reading's choices."""
    m = dict(cfg["model"], **{d: cell[d] for d in CELL_DIMS})
    if dl is not None:
        lo, hi = dl["length_bounds"]
        m["length"] = dict(m["length"], l_min_mm=float(lo), l_max_mm=float(hi))
        m["dt_follows_length"] = dl["dt_follows_length"]
    return m


def record_interval(dt: float, frames_s: float) -> float:
    """Frames of a reading's runs: every step for a step of at least ``frames_s``, else the smallest
    multiple of dt at or above it."""
    return dt if dt >= frames_s else dt * math.ceil(frames_s / dt - 1e-9)


def whole_frames(duration: float, rec: float) -> float:
    """``duration`` rounded up to a whole number of frames (a step of 0.862 s does not tile 10000 s)."""
    return rec * math.ceil(duration / rec - 1e-9)


def merged_exit_lengths(min_exit_s: float, si: float) -> int:
    """How many exit lengths (k = 1, 2, ... sampling intervals) a minimum exit merges: k si < m
    (to events.EXIT_TOL_S); 0 is any exit."""
    return max(0, math.ceil((min_exit_s - events.EXIT_TOL_S) / si - 1e-9) - 1) if min_exit_s > events.EXIT_TOL_S else 0


def analysis_grid(cfg: dict, rec: float) -> list[dict]:
    """The distinct analyses of a run recorded every ``rec`` s: every (sampling, stay end, d_c) of the
    grid, those that are the same computation once, with the grid values each ``stands_for``."""
    an = cfg["readings"]["analysis"]
    rows: dict = {}
    for s, m, d_c in itertools.product(an["sample_s"], an["min_exit_s"], an["d_c_mm"]):
        si = rec if s == FRAMES else rec * math.ceil(float(s) / rec - 1e-9)
        k = merged_exit_lengths(float(m), si)
        key = (round(si, 9), k, float(d_c))
        if key not in rows:
            rows[key] = {"sample_interval_s": si, "stay_end_rule": "min_exit", "min_exit_s": float(m), "d_c_mm": float(d_c), "merged_exits": k,
                         "stands_for": []}
        rows[key]["stands_for"].append({"sample_s": s, "min_exit_s": float(m)})
    return list(rows.values())


def combinations(cfg: dict) -> int:
    """How many combinations of the screening's discrete choices there are (before merging): cells x
    sampling x minimum exits x d_c."""
    an = cfg["readings"]["analysis"]
    return len(cells(cfg)) * len(an["sample_s"]) * len(an["min_exit_s"]) * len(an["d_c_mm"])


def _run(cfg: dict, name: str, chamber: dict, Pe: float, model: dict, v_r, fluct: bool, lanes: int, duration: float, rec: float) -> dict:
    return {"name": name, "chamber": dict(chamber), "Pe": float(Pe), "model": _model_params(model, Pe, v_r, fluct), "n_shards": 1,
            "lanes": int(lanes), "shard_duration_s": float(whole_frames(duration, rec)), "record_interval_s": float(rec),
            "burn_in_s": float(cfg["analysis"]["burn_in_s"]), "seed": int(cfg["seed"])}


def _chambers(cfg: dict) -> tuple[dict, dict]:
    return (cfg["chambers"].get("square40", {"shape": "square", "size_mm": 40.0}), cfg["chambers"].get("circle20", {"shape": "circle", "size_mm": 20.0}))


#: run names of the screening start with this and the screening's index (workflow: simulated in batches)
SCREEN_PREFIX = "rd"
#: run names of the refinement
REFINE_PREFIX = "rf"


def screening_runs(cfg: dict, cell: dict, rep: int) -> dict:
    """The Pe sweep of one cell in screening ``rep``: run name -> spec (named after the cell and the
    screening: each screening draws its own streams)."""
    rc = cfg["readings"]
    sc, r = rc["screening"], rc["runs"]
    rec = record_interval(cell["dt_s"], r["frames_s"])
    sq, _ = _chambers(cfg)
    model = model_of(cfg, cell)
    out = {}
    for pe in r["Pe"]:
        name = f"{SCREEN_PREFIX}{rep}-{cell_name(cfg, cell)}-pe{pe:g}"
        out[name] = _run(cfg, name, sq, pe, model, None, False, sc["lanes"], sc["shard_duration_s"], rec)
    return out


def group_name(rep: int, dt: float) -> str:
    """The name of screening ``rep``'s job at step ``dt`` (its files under results/readings/screen/)."""
    return f"s{rep}-dt{dt:g}"


def screening_groups(cfg: dict) -> list[dict]:
    """The screening's jobs: one per (screening, dt), its cells and their runs."""
    rc = cfg["readings"]
    out = []
    all_cells = cells(cfg)
    for rep in range(rc["screening"]["repeats"]):
        for dt in rc["simulation"]["dt_s"]:
            mine = [c for c in all_cells if c["dt_s"] == dt]
            out.append({"name": group_name(rep, dt), "screening": rep, "dt_s": dt, "cells": mine, "runs": [screening_runs(cfg, c, rep) for c in mine]})
    return out


def _stays_grid(spec: dict, shards: list[dict], grid: list[dict], burn_in_s: float) -> tuple[list[np.ndarray], float]:
    """The stays of one run under every analysis of ``grid``: tau arrays (concatenated over rods), and
    the rod-seconds analysed.  Each sampling interval's heads are computed once, each d_c's corner
    labels once (analysis.heads, Chamber.region), then every stay end rule on them."""
    chamber = geometry.from_spec(spec["chamber"])
    taus: list[list] = [[] for _ in grid]
    rod_s = 0.0
    by_si: dict = {}
    for i, a in enumerate(grid):
        by_si.setdefault(a["sample_interval_s"], {}).setdefault(a["d_c_mm"], []).append(i)
    for data in shards:
        for rod in simio.rods(data):
            rod_s += max(0.0, float(rod["t"][-1]) - burn_in_s)
            for si, by_dc in by_si.items():
                fr = analysis.sample(rod, burn_in_s, si)
                _, head, near = analysis.heads(chamber, fr)
                for d_c, ids in by_dc.items():
                    _, corner = chamber.region(head, d_c, near)
                    for i in ids:
                        taus[i].append(events.corner_stays(fr["t"], corner, grid[i]["stay_end_rule"], grid[i]["min_exit_s"]).tau)
    return [np.concatenate(t) if t else np.zeros(0) for t in taus], rod_s


def claims(rc: dict) -> tuple[list[dict], list[dict]]:
    """The calibration and the held-out (validation) claims, from workflow/paper_values.yaml."""
    by_id = {c["id"]: c for c in paper.load()["claims"]}
    return [by_id[i] for i in rc["calibration"]], [by_id[i] for i in rc["validation"]]


def discrepancy(claim: dict, z: float) -> float:
    """A claim's term of the score: z^2 for a value ("equals the paper within its tolerance"); for an
    ordering claim ("below"/"above" a reference) only the wrong side counts, max(0, z)^2 or
    max(0, -z)^2, so a claim met by a wide margin adds nothing."""
    if claim["compare"] == "below":
        return max(0.0, z) ** 2
    if claim["compare"] == "above":
        return max(0.0, -z) ** 2
    return z * z


def score(metrics: dict, calib: list[dict], valid: list[dict]) -> dict:
    """z and verdict of every claim, and the two sums of z^2 (a claim without a z, e.g. not measured,
    counts as missing and is listed; a reading missing a calibration claim scores inf)."""
    terms, missing, verdicts = {}, [], {}
    for c in calib + valid:
        ev = scorecard.evaluate(c, metrics)
        verdicts[c["id"]] = ev["verdict"]
        z = ev["z"]
        if z is None or not math.isfinite(z):
            missing.append(c["id"])
        else:
            terms[c["id"]] = z
    s_cal = sum(discrepancy(c, terms[c["id"]]) for c in calib if c["id"] in terms)
    s_val = sum(discrepancy(c, terms[c["id"]]) for c in valid if c["id"] in terms)
    return {"z": terms, "missing": missing, "calibration": s_cal if all(c["id"] in terms for c in calib) else math.inf,
            "validation": s_val, "validation_n": sum(c["id"] in terms for c in valid), "verdicts": verdicts}


def _num(m: dict | None) -> dict | None:
    return None if m is None else {k: m.get(k) for k in ("value", "se", "ci_low", "ci_high", "n")}


def _screen_row(cfg: dict, group: dict, cell: dict, runs: dict, a: dict, taus: list[np.ndarray], rod_s_main: float) -> dict:
    """One reading of a screening: the calibration numbers of analysis ``a`` of ``cell`` from its
    stays at every Pe of the sweep (``taus``, in the order of ``runs``), by the same code as Fig. 5."""
    rc = cfg["readings"]
    r, sc = rc["runs"], rc["screening"]
    calib, _ = claims(rc)
    names = list(runs)
    levels = [paper.value("E_tau_mean")]  # the calibration claim's level: the experiment's <tau> (37 s)
    p5 = {"analysis": {"bootstrap_resamples": sc["bootstrap_resamples"]}, "target_config": {"levels_s": levels},
          "experiments": {e: runs[e] for e in names}, "roles": {"sweep": names}}
    m5, _ = fig5.measure(p5, {"sweep": [{"stay_tau": t} for t in taus]}, {})
    s = score({"fig5": {"metrics": m5}}, calib, [])
    t13 = m5[f"mean_tau_Pe{r['Pe_main']:g}"]
    tau_main = taus[r["Pe"].index(r["Pe_main"])]
    rel = t13["se"] / t13["value"] if t13["value"] and t13["se"] is not None else math.inf
    n_long = int((tau_main >= cfg["analysis"]["tau_split_s"]).sum())
    return {"screening": group["screening"], "cell": cell, "cell_name": cell_name(cfg, cell), "record_interval_s": record_interval(cell["dt_s"], r["frames_s"]),
            "analysis": {k: a[k] for k in ("sample_interval_s", "stay_end_rule", "min_exit_s", "d_c_mm", "merged_exits")},
            "stands_for": a["stands_for"], "score": s, "calibration": s["calibration"],
            "tau_of_pe": {f"{pe:g}": _num(m5[f"mean_tau_Pe{pe:g}"]) for pe in r["Pe"]},
            "pe37": _num(m5.get("Pe_at_tau37")), "rel_se_main": rel, "n_stays_main": int(len(tau_main)),
            "n_long_main": n_long, "long_rate_main": n_long / rod_s_main if rod_s_main else 0.0, "rod_s_main": rod_s_main,
            "runs": names, "topup_lanes": 0}


def _stays_key(i: int, pe: float) -> str:
    return f"row{i}_pe{pe:g}"


def screen(cfg: dict, group: dict, loaded: dict, log=print) -> tuple[list[dict], dict]:
    """Every distinct analysis of every cell of one screening job: its calibration numbers and score.

    ``loaded``: run name -> its shards (loaded).  A row per (cell, analysis), with <tau> at every Pe
    (its se and number of stays), the Pe at 37 s, the calibration z's and sum, se(<tau>)/<tau> at
    Pe_main and the count and rate of stays >= analysis.tau_split_s there (for the refinement).
    Also the stays (every Pe) of each reading whose se(<tau>)/<tau> at Pe_main exceeds
    ``screening.max_rel_se``: the top-up (:func:`topup_plan`, :func:`rescreen`) adds rods to its
    Pe_main run and evaluates it again from them."""
    rc = cfg["readings"]
    r = rc["runs"]
    burn = cfg["analysis"]["burn_in_s"]
    rows, kept = [], {}
    for cell, runs in zip(group["cells"], group["runs"]):
        grid = analysis_grid(cfg, record_interval(cell["dt_s"], r["frames_s"]))
        names = list(runs)
        taus, rod_s = {}, {}
        for e in names:
            taus[e], rod_s[e] = _stays_grid(runs[e], loaded[e], grid, burn)
        main = names[r["Pe"].index(r["Pe_main"])]
        for i, a in enumerate(grid):
            row = _screen_row(cfg, group, cell, runs, a, [taus[e][i] for e in names], rod_s[main])
            if row["rel_se_main"] > rc["screening"]["max_rel_se"]:
                for pe, e in zip(r["Pe"], names):
                    kept[_stays_key(len(rows), pe)] = taus[e][i]
            rows.append(row)
        log(f"{cell_name(cfg, cell)}: {len(grid)} analyses, best calibration {min(x['calibration'] for x in rows[-len(grid):]):.3g}")
    return rows, kept


def _extra_lanes(have: int, factor: float, safety: float, cap: int) -> int:
    """Rods to add to ``have`` rods so that an error falling as 1/sqrt(rods) falls by sqrt(factor)
    more, with ``safety``: ceil(have x factor x safety) - have, at least 1 and at most ``cap`` (also
    where the factor is unknown: no stay, no error estimate)."""
    if not math.isfinite(factor):
        return int(cap)
    return int(min(cap, max(1, math.ceil(have * factor * safety) - have)))


#: run names of the screening's top-up runs (fresh streams: a name of their own)
TOPUP_PREFIX = "rx"


def topup_plan(cfg: dict, screened: list[dict]) -> list[dict]:
    """The screening's second stage: every (screening, cell) with a reading whose se(<tau>)/<tau> at
    Pe_main exceeds ``screening.max_rel_se`` gets one more Pe_main run with fresh streams, its rods
    planned from the worst such reading (the se falls as 1/sqrt(rod-seconds): rods x
    (rel se / max_rel_se)^2 x topup_safety, at most topup_max_lanes more).  The readings within it
    keep their first-stage numbers."""
    rc = cfg["readings"]
    sc, r = rc["screening"], rc["runs"]
    worst: dict = {}  # (screening, cell name) -> (largest rel se above max_rel_se, the cell)
    for row in screened:
        k = (row["screening"], row["cell_name"])
        if row["rel_se_main"] > sc["max_rel_se"] and row["rel_se_main"] > worst.get(k, (0.0, None))[0]:
            worst[k] = (row["rel_se_main"], row["cell"])
    out = []
    sq, _ = _chambers(cfg)
    for (rep, name), (rel, cell) in sorted(worst.items(), key=lambda kv: kv[0]):
        lanes = _extra_lanes(sc["lanes"], (rel / sc["max_rel_se"]) ** 2, sc["topup_safety"], sc["topup_max_lanes"])
        run = f"{TOPUP_PREFIX}{rep}-{name}-pe{r['Pe_main']:g}"
        spec = _run(cfg, run, sq, r["Pe_main"], model_of(cfg, cell), None, False, lanes, sc["shard_duration_s"], record_interval(cell["dt_s"], r["frames_s"]))
        out.append({"group": group_name(rep, cell["dt_s"]), "screening": rep, "cell_name": name, "worst_rel_se": rel, "lanes": lanes,
                    "run": run, "spec": spec})
    return out


def rescreen(cfg: dict, group: dict, rows: list[dict], kept: dict, topups: list[dict], loaded: dict, log=print) -> list[dict]:
    """The screening job's rows after its top-up runs (``topups``: this group's entries of
    :func:`topup_plan`, ``loaded``: run -> its shards): every reading above ``max_rel_se`` is
    evaluated again, its Pe_main stays those of the first stage and of the top-up run together.
    The rows of the others are unchanged."""
    rc = cfg["readings"]
    r = rc["runs"]
    burn = cfg["analysis"]["burn_in_s"]
    by_cell = {t["cell_name"]: t for t in topups}
    cells_of = {cell_name(cfg, c): (c, runs) for c, runs in zip(group["cells"], group["runs"])}
    out = list(rows)
    todo: dict = {}
    for i, row in enumerate(rows):
        if _stays_key(i, r["Pe_main"]) in kept:
            todo.setdefault(row["cell_name"], []).append(i)
    for name, ids in todo.items():
        t = by_cell[name]
        cell, runs = cells_of[name]
        grid = [dict(rows[i]["analysis"], stands_for=rows[i]["stands_for"]) for i in ids]
        extra, rod_s = _stays_grid(t["spec"], loaded[t["run"]], grid, burn)
        for j, i in enumerate(ids):
            taus = [kept[_stays_key(i, pe)] for pe in r["Pe"]]
            k = r["Pe"].index(r["Pe_main"])
            taus[k] = np.concatenate([taus[k], extra[j]])
            row = _screen_row(cfg, group, cell, runs, grid[j], taus, rows[i]["rod_s_main"] + rod_s)
            out[i] = dict(row, topup_lanes=t["lanes"], rel_se_main_first=rows[i]["rel_se_main"], runs=rows[i]["runs"] + [t["run"]])
        log(f"{name}: {len(ids)} readings topped up with {t['lanes']} rods; largest rel se now {max(out[i]['rel_se_main'] for i in ids):.1%}")
    return out


def reading_key(row: dict) -> tuple:
    """What identifies a screened reading across screenings: its cell and its analysis."""
    c, a = row["cell"], row["analysis"]
    return tuple(c[d] for d in CELL_DIMS) + (round(a["sample_interval_s"], 9), a["merged_exits"], a["d_c_mm"])


def calibrated(rows: list[dict], rc: dict) -> list[dict]:
    return [r for r in rows if r["calibration"] <= rc["calibrated_score"]]


def refinement_plan(cfg: dict, screened: list[dict]) -> list[dict]:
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
        e = by_key.setdefault(k, {"cell": r["cell"], "cell_name": r["cell_name"], "analysis": r["analysis"], "stands_for": r["stands_for"],
                                  "record_interval_s": r["record_interval_s"], "screenings": {}})
        e["screenings"][str(r["screening"])] = {"calibration": r["calibration"], "z": r["score"]["z"], "long_rate_main": r["long_rate_main"],
                                                "tau13": r["tau_of_pe"][f"{rc['runs']['Pe_main']:g}"], "pe37": r["pe37"]}
    need = min(ref["min_long_stays"], math.ceil(1.0 / ref["max_rel_se_tau_b"] ** 2)) * ref["safety"]
    burn = cfg["analysis"]["burn_in_s"]
    per_rod = ref["shard_duration_s"] - burn
    plans: dict = {}
    for k, e in sorted(by_key.items(), key=lambda kv: kv[0]):
        p = plans.setdefault(e["cell_name"], {"cell": e["cell"], "cell_name": e["cell_name"], "readings": [], "lanes": ref["min_lanes"]})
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
    sq, circ = _chambers(cfg)
    base = f"{prefix or REFINE_PREFIX}-{cell_name(cfg, cell)}"
    dur = ref["shard_duration_s"]
    specs = {}
    main = f"{base}-main"
    specs[main] = _run(cfg, main, sq, r["Pe_main"], model_of(cfg, cell), None, False, lanes, dur, rec)
    dl = {}
    for v in dl_variants(cfg):
        n = f"{base}-dl-{dl_name(v)}"
        specs[n] = _run(cfg, n, sq, r["Pe_main"], model_of(cfg, cell, v), None, True, lanes, dur, rec)
        dl[dl_name(v)] = n
    roles = {"main": main, "dl": dl}
    if circle:
        roles["circle"] = f"{base}-circle"
        specs[roles["circle"]] = _run(cfg, roles["circle"], circ, r["circle_Pe"], model_of(cfg, cell), r["circle_v_r_mm_s"], False, max(4, lanes // 4), dur, rec)
    return {"roles": roles, "specs": specs}


#: run names of the refinement's second round
REFINE2_PREFIX = "rf2"


def _short_factor(row: dict, ref: dict) -> float:
    """How many times the rods a refined evaluation short of the statistics needs, by whichever
    criterion is nearer: min(min_long_stays / long stays, (se(tau_b)/tau_b / max_rel_se_tau_b)^2),
    the worst of D_l = 0 and with D_l (0 where both are met)."""
    f = 0.0
    for tag, n in row["n_long"].items():
        rel = row["rel_se_tau_b"][tag]
        rel = math.inf if rel is None else rel
        if n >= ref["min_long_stays"] or rel <= ref["max_rel_se_tau_b"]:
            continue
        f = max(f, min(ref["min_long_stays"] / n if n else math.inf, (rel / ref["max_rel_se_tau_b"]) ** 2))
    return f


def refine_more_plan(cfg: dict, plan: list[dict], refined: list[list[dict]]) -> list[dict]:
    """The refinement's second round: every refined cell (index ``c`` of ``plan``, its first-round
    rows ``refined[c]``) with an evaluation short of the statistics gets more rods for its Pe_main
    and D_l runs, fresh streams, planned from the evaluation furthest short (:func:`_short_factor`,
    x refine.safety, at most refine.max_lanes more).  Its readings are then evaluated on both rounds'
    rods together (:func:`refine`; the circle keeps its first-round rods)."""
    ref = cfg["readings"]["refine"]
    out = []
    for c, (p, rows) in enumerate(zip(plan, refined)):
        f = max((_short_factor(r, ref) for r in rows if not r["statistics_met"]), default=0.0)
        if f == 0.0:
            continue
        extra = _extra_lanes(p["lanes"], f, ref["safety"], ref["max_lanes"])
        runs = refinement_runs(cfg, p["cell"], extra, prefix=REFINE2_PREFIX, circle=False)
        first = p["runs"]["roles"]
        pairs = {first["main"]: runs["roles"]["main"], **{first["dl"][d]: runs["roles"]["dl"][d] for d in first["dl"]}}
        out.append({"c": c, "cell_name": p["cell_name"], "lanes": p["lanes"], "extra_lanes": extra, "factor": f,
                    "short": sum(not r["statistics_met"] for r in rows), "of": len(rows), "runs": runs, "adds_to": pairs})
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


def refine(cfg: dict, plan_cell: dict, loaded: dict, log=print) -> list[dict]:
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
    fmodel = {"l_r_mm": model["l_r_mm"], "dt_s": model["dt_s"], "sliding": model["sliding"], "v_r_mm_s": model["v_r_mm_s"]}
    n_fits = math.prod(len(v) for v in fit_values)
    rows = []
    for reading in plan_cell["readings"]:
        params = dict(cfg["analysis"], **{k: reading["analysis"][k] for k in ("sample_interval_s", "stay_end_rule", "min_exit_s", "d_c_mm")})
        # the study's resampling (replicate.sensitivity.point): lighter than the figures'
        an = dict(params, tau_fit="ml", psi_fit="moments", bootstrap_resamples=min(500, params["bootstrap_resamples"]), mixture_bootstrap=30)
        A = {e: analysis.analyse_experiment(specs[e], loaded[e], params) for e in specs}
        c = roles["circle"]
        m4, _ = fig4e.measure({"model": fmodel, "roles": {"radii": [c]}, "experiments": {c: specs[c]}}, {"radii": [A[c]]}, {})
        for dname, dl_run in roles["dl"].items():
            by_role = {"rigid": A[roles["main"]], "fluct": A[dl_run]}
            m9, _ = fig9.measure({"analysis": an}, by_role, {})
            m8, _ = fig8.measure({"analysis": an, "model": fmodel}, by_role, {})
            n_long = {tag: int((A[e]["stay_tau"] >= split).sum()) for tag, e in (("Dl0", roles["main"]), ("Dl3.6", dl_run))}
            for tf, pf in itertools.product(*fit_values):
                m = refit(m9, tf, pf)
                s = score({"fig9": {"metrics": m}, "fig8": {"metrics": m8}, "fig4e": {"metrics": m4}}, [], valid)
                rel = {}
                for tag in n_long:
                    tb = m[f"tau_b_{tag}"]
                    rel[tag] = tb["se"] / tb["value"] if tb and tb.get("value") and tb.get("se") is not None else math.inf
                enough = all(n_long[t] >= ref["min_long_stays"] or rel[t] <= ref["max_rel_se_tau_b"] for t in n_long)
                rows.append({"cell": plan_cell["cell"], "cell_name": plan_cell["cell_name"], "analysis": reading["analysis"],
                             "record_interval_s": reading["record_interval_s"],
                             "stands_for": reading["stands_for"], "screenings": reading["screenings"], "dl": dname, "tau_fit": tf, "psi_fit": pf,
                             "lanes": plan_cell["lanes"], "round": plan_cell.get("round", 1), "score": s, "validation": s["validation"], "n_long": n_long, "rel_se_tau_b": rel,
                             "statistics_met": enough,
                             "numbers": {k: _num(m.get(k)) for k in ("tau_a_Dl0", "tau_b_Dl0", "tau_a_Dl3.6", "tau_b_Dl3.6", "psi_c_mean_Dl0",
                                                                        "psi_c_sd_Dl0")}})
        log(f"{plan_cell['cell_name']} {reading['analysis']}: best validation {min(x['validation'] for x in rows[-len(roles['dl']) * n_fits:]):.3g}")
    return rows


def as_protocol(cfg: dict, row: dict) -> dict:
    """A reading as a scenario overlay (model and analysis sections) for ``protocols/``."""
    model = {d: row["cell"][d] for d in CELL_DIMS}
    an = {k: row["analysis"][k] for k in ("sample_interval_s", "stay_end_rule", "min_exit_s", "d_c_mm")}
    if "dl" in row:
        v = next(v for v in dl_variants(cfg) if dl_name(v) == row["dl"])
        model["length"] = {"l_min_mm": v["length_bounds"][0], "l_max_mm": v["length_bounds"][1]}
        model["dt_follows_length"] = v["dt_follows_length"]
        an.update(tau_fit=row["tau_fit"], psi_fit=row["psi_fit"])
    return {"model": model, "analysis": an}
