"""Which reading of the paper reproduces the paper?  A joint search over its open choices.

A *reading* fixes every choice the paper leaves open: the simulation's (time step dt, the head's
sliding realisation, what a wall hit removes, the length bounds -- main text or SI -- and whether D_t
follows l(t)) and the analysis' (sampling interval, what ends a
corner stay, the corner radius d_c, the fit methods).  The space, the score, the calibration and
the held-out claims are fixed in ``config.yaml`` (``readings:``) before any search is run.

Search (:func:`simulation_design`, :func:`analysis_design`): a scrambled Sobol design
(:class:`scipy.stats.qmc.Sobol`) over the simulation dimensions; for each simulation point its runs
(a mini Pe sweep, the D_l run, the circle) are simulated once and every point of a second Sobol
design over the analysis dimensions re-analyses them (no new simulation).  The workflow simulates
and analyses every run with its own rules, through the shared caches of replicate.scenarios
(workflow/rules/readings.smk); this module plans the points (:func:`screening`,
:func:`refinement`) and scores them (:func:`score_point`).  Refinement: the
``refine.keep`` readings with the lowest calibration score are run again with ``refine.factor``
times the rods and fresh random streams, and ranked on those numbers.

Score (:func:`score`): for every claim its z-distance (ours - paper) / sqrt(tolerance^2 + se^2),
as the scorecard computes it (``replicate.scorecard``); the calibration score is the sum of z^2
(one-sided for an ordering claim, :func:`discrepancy`) over the calibration claims (those the paper itself used to set its model: <tau> at Pe = 13 and the
Pe at which <tau> reaches 37 s), the validation score the same over the held-out claims.  Both sums
and every term are reported.
"""
from __future__ import annotations

import math

import numpy as np

from . import paper, scorecard, sensitivity
from .plan import _model_params

#: the sampling value meaning "every frame of the run"
FRAMES = "frames"


def design_seed(cfg: dict, index: int | None = None) -> np.random.SeedSequence:
    """The Sobol scrambling seed: from the config's seed and readings.design.seed (and the index of
    the simulation point for its analysis design), never from --cores or the order of jobs."""
    key = [cfg["readings"]["design"]["seed"]] + ([] if index is None else [int(index)])
    return np.random.SeedSequence(cfg["seed"], spawn_key=tuple(key))


def _sobol(d: int, n: int, seed) -> np.ndarray:
    from scipy.stats import qmc

    m = max(0, math.ceil(math.log2(max(n, 1))))
    return qmc.Sobol(d, scramble=True, seed=np.random.default_rng(seed)).random_base2(m)[:n]


def _pick(u: float, values: list):
    return values[min(int(u * len(values)), len(values) - 1)]


def simulation_design(rc: dict, seed) -> list[dict]:
    """The simulation points: {"dt_s", "sliding", "wall_rule", "length_bounds", "dt_follows_length"} for
    each of ``design.n_simulation`` (the last two act on the D_l run only)."""
    sim = rc["simulation"]
    u = _sobol(5, rc["design"]["n_simulation"], seed)
    return [{"dt_s": float(_pick(a, sim["dt_s"])), "sliding": _pick(b, sim["sliding"]), "wall_rule": _pick(c, sim["wall_rule"]),
             "length_bounds": list(_pick(d, sim["length_bounds_mm"])), "dt_follows_length": bool(_pick(e, sim["dt_follows_length"]))} for a, b, c, d, e in u]


def model_of(cfg: dict, sim: dict) -> dict:
    """The model section of a simulation point: the config's, with the point's choices."""
    m = dict(cfg["model"], dt_s=sim["dt_s"], sliding=sim["sliding"], wall_rule=sim["wall_rule"],
             dt_follows_length=sim.get("dt_follows_length", cfg["model"]["dt_follows_length"]))
    if sim.get("length_bounds") is not None:
        lo, hi = sim["length_bounds"]
        m["length"] = dict(m["length"], l_min_mm=float(lo), l_max_mm=float(hi))
    return m


def record_interval(dt: float, frames_s: float) -> float:
    """Frames of a reading's runs: every step for a step of at least ``frames_s``, else the smallest
    multiple of dt at or above it."""
    return dt if dt >= frames_s else dt * math.ceil(frames_s / dt - 1e-9)


def analysis_design(rc: dict, seed: int, rec: float) -> list[dict]:
    """The analysis points of one simulation point (frames every ``rec`` s): analysis overlays.

    A sampling interval is rounded up to a whole number of frames; "frames" is every frame."""
    an = rc["analysis"]
    u = _sobol(5, rc["design"]["n_analysis"], seed)
    out = []
    for a, b, c, d, e in u:
        s = _pick(a, an["sample_s"])
        si = rec if s == FRAMES else rec * math.ceil(float(s) / rec - 1e-9)
        lo, hi = an["min_exit_s"]
        m = lo + b * (hi - lo)
        dlo, dhi = an["d_c_mm"]
        out.append({"sample_interval_s": si, "stay_end_rule": "min_exit", "min_exit_s": m, "d_c_mm": dlo + c * (dhi - dlo),
                    "tau_fit": _pick(d, an["tau_fit"]), "psi_fit": _pick(e, an["psi_fit"])})
    return out


def runs_of(cfg: dict, name: str, model: dict, rec: float, lanes: int) -> tuple[dict, dict]:
    """Roles and specs of one reading's runs (the sensitivity study's roles: main, sweep, dl, circle)."""
    rc = cfg["readings"]
    r = rc["runs"]
    sq = cfg["chambers"].get("square40", {"shape": "square", "size_mm": 40.0})
    circ = cfg["chambers"].get("circle20", {"shape": "circle", "size_mm": 20.0})
    specs = {}

    def add(run, chamber, Pe, v_r, fluct, duration):
        specs[run] = {"name": run, "chamber": dict(chamber), "Pe": float(Pe), "model": _model_params(model, Pe, v_r, fluct), "n_shards": 1,
                      "lanes": int(lanes), "shard_duration_s": float(duration), "record_interval_s": float(rec),
                      "burn_in_s": float(cfg["analysis"]["burn_in_s"]), "seed": int(cfg["seed"])}
        return run

    dur = r["shard_duration_s"]
    sweep = [add(f"{name}_pe{pe:g}", sq, pe, None, False, dur) for pe in r["Pe"]]
    roles = {"main": sweep[r["Pe"].index(r["Pe_main"])], "sweep": sweep, "dl": add(f"{name}_dl", sq, r["Pe_main"], None, True, dur),
             "circle": add(f"{name}_circle", circ, r["circle_Pe"], r["circle_v_r_mm_s"], False, dur)}
    return roles, specs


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
    """z of every claim, and the two sums of z^2 (a claim without a z, e.g. not measured, counts as
    missing and is listed)."""
    terms, missing = {}, []
    for c in calib + valid:
        z = scorecard.evaluate(c, metrics)["z"]
        if z is None or not math.isfinite(z):
            missing.append(c["id"])
        else:
            terms[c["id"]] = z
    s_cal = sum(discrepancy(c, terms[c["id"]]) for c in calib if c["id"] in terms)
    s_val = sum(discrepancy(c, terms[c["id"]]) for c in valid if c["id"] in terms)
    n_ok = sum(c["id"] in terms for c in valid)
    verdicts = {c["id"]: scorecard.evaluate(c, metrics)["verdict"] for c in calib + valid}
    return {"z": terms, "missing": missing, "calibration": s_cal if all(c["id"] in terms for c in calib) else math.inf,
            "validation": s_val, "validation_n": n_ok, "verdicts": verdicts}


def point_plan(cfg: dict, name: str, sim: dict, analyses: list[dict], lanes: int) -> dict:
    """One simulation point of the search: its runs (roles and specs, named after ``name``: their
    random streams follow the names) and its analysis points (overlays, and the full analysis
    sections).  The workflow simulates and analyses the runs with its own rules, through the shared
    caches (replicate.scenarios); :func:`score_point` then fits and scores."""
    rc = cfg["readings"]
    model = model_of(cfg, sim)
    rec = record_interval(sim["dt_s"], rc["runs"]["frames_s"])
    roles, specs = runs_of(cfg, name, model, rec, lanes)
    return {"name": name, "simulation": sim, "analyses": analyses, "analysis_configs": [dict(cfg["analysis"], **over) for over in analyses],
            "record_interval_s": rec, "lanes": lanes, "model": model, "roles": roles, "specs": specs}


def screening(cfg: dict) -> list[dict]:
    """The screening's simulation points (:func:`point_plan`), from the Sobol designs."""
    rc = cfg["readings"]
    out = []
    for i, sim in enumerate(simulation_design(rc, design_seed(cfg))):
        rec = record_interval(sim["dt_s"], rc["runs"]["frames_s"])
        out.append(point_plan(cfg, f"reading{i}", sim, analysis_design(rc, design_seed(cfg, i), rec), rc["runs"]["lanes"]))
    return out


def refinement(cfg: dict, lead: dict, k: int) -> dict:
    """Leader ``k`` of the screening again: ``refine.factor`` times the rods, fresh streams (new names)."""
    rc = cfg["readings"]
    return point_plan(cfg, f"leader{k}", lead["simulation"], [lead["analysis"]], rc["runs"]["lanes"] * rc["refine"]["factor"])


def score_point(cfg: dict, pp: dict, analysed: list[dict], log=print) -> list[dict]:
    """Score every analysis point of the simulation point ``pp``: ``analysed[k]`` maps each run to its
    analysis under analysis point k (made by the workflow's analysis rules)."""
    rc = cfg["readings"]
    calib, valid = claims(rc)
    name, sim = pp["name"], pp["simulation"]
    rows = []
    for k, (over, an) in enumerate(zip(pp["analyses"], pp["analysis_configs"])):
        variant = {"choice": "reading", "label": f"{name}/a{k}", "overlay": {"model": sim, "analysis": over}, "model": pp["model"], "analysis": an}
        pt = sensitivity.point(f"{name}_a{k}", variant, pp["roles"], pp["specs"], analysed[k])
        sc = score(pt["metrics"], calib, valid)
        rows.append({"reading": f"{name}/a{k}", "simulation": sim, "analysis": over, "record_interval_s": pp["record_interval_s"], "lanes": pp["lanes"],
                     "score": sc, "numbers": {key: sensitivity._get(pt, tgt, met) for key, tgt, met, _, _ in sensitivity.NUMBERS}, "seeds": pt["seeds"],
                     "tau_of_pe": {f"{pe:g}": sensitivity._get(pt, "fig5", f"mean_tau_Pe{pe:g}") for pe in rc["runs"]["Pe"]}})
        log(f"{name}/a{k}: calibration {sc['calibration']:.3g}, validation {sc['validation']:.3g}")
    return rows


def leaders(rows: list[dict], keep: int) -> list[dict]:
    return sorted(rows, key=lambda r: (r["score"]["calibration"], r["score"]["validation"]))[:keep]


def as_protocol(row: dict) -> dict:
    """A reading as a protocol overlay (model and analysis sections) for ``protocols/``."""
    sim, an = row["simulation"], dict(row["analysis"])
    model = {"dt_s": sim["dt_s"], "sliding": sim["sliding"], "wall_rule": sim["wall_rule"], "dt_follows_length": sim.get("dt_follows_length", False)}
    if sim.get("length_bounds") is not None:
        model["length"] = {"l_min_mm": float(sim["length_bounds"][0]), "l_max_mm": float(sim["length_bounds"][1])}
    return {"model": model, "analysis": an}


def table_markdown(rows: list[dict], calib: list[dict], valid: list[dict]) -> str:
    ids = [c["id"] for c in calib + valid]
    head = ["reading", "dt (s)", "sliding", "wall rule", "l bounds (mm)", "D_t follows l", "sampling (s)", "min exit (s)", "d_c (mm)", "tau fit", "psi fit", "calibration sum z^2",
            "validation sum z^2"] + ids
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        s, a, sc = r["simulation"], r["analysis"], r["score"]
        cells = [r["reading"], f"{s['dt_s']:g}", s["sliding"], s["wall_rule"], "-".join(f"{b:g}" for b in s["length_bounds"]) if s.get("length_bounds") else "", str(s.get("dt_follows_length", False)),
                 f"{a['sample_interval_s']:g}", f"{a['min_exit_s']:.2f}",
                 f"{a['d_c_mm']:.2f}", a["tau_fit"], a["psi_fit"], f"{sc['calibration']:.3g}", f"{sc['validation']:.3g}"]
        cells += [f"{sc['z'][i]:+.1f}" if i in sc["z"] else "" for i in ids]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
