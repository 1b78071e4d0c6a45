"""The screening: each cell's Pe sweep, every distinct analysis of it -> the calibration claims
(:func:`screen`), and its second stage: one more Pe_main run for every cell with a reading above
``screening.max_rel_se`` (:func:`topup_plan`), those readings evaluated again (:func:`rescreen`).
"""
from __future__ import annotations

import math

import numpy as np

from .. import analysis, evaluation, events, geometry, paper, simio
from .design import (
    SCREEN_PREFIX,
    SPACE,
    analysis_grid,
    cell_name,
    cells,
    claims,
    metric_numbers,
    model_of,
    record_interval,
    run_spec,
    score,
    square_and_circle,
    whole_frames,
)
from .rows import Screened


def screening_runs(cfg: dict, cell: dict, rep: int) -> dict:
    """The Pe sweep of one cell in screening ``rep``: run name -> spec (named after the cell and the
    screening: each screening draws its own streams)."""
    rc = cfg["readings"]
    sc, r = rc["screening"], rc["runs"]
    rec = record_interval(cell["dt_s"], r["frames_s"])
    sq, _ = square_and_circle(cfg)
    model = model_of(cfg, cell)
    out = {}
    for pe in r["Pe"]:
        name = f"{SCREEN_PREFIX}{rep}-{cell_name(cfg, cell)}-pe{pe:g}"
        out[name] = run_spec(cfg, name=name, chamber=sq, Pe=pe, model=model, length_fluctuations=False,
                             lanes=sc["lanes"], duration_s=sc["shard_duration_s"], record_interval_s=rec)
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
            out.append(
                {
                    "name": group_name(rep, dt),
                    "screening": rep,
                    "dt_s": dt,
                    "cells": mine,
                    "runs": [screening_runs(cfg, c, rep) for c in mine],
                }
            )
    return out


#: the analysis fields the screening's stays are computed under (:func:`stays_grid`; merged_exits is
#: what min_exit_s merges at the sampling interval): a searched field outside it needs its computation here
SCREENED_FIELDS = ("sample_interval_s", "stay_end_rule", "min_exit_s", "d_c_mm", "merged_exits")


def stays_grid(spec: dict, shards: list[dict], grid: list[dict], burn_in_s: float) -> tuple[list[np.ndarray], float]:
    """The stays of one run under every analysis of ``grid``: tau arrays (concatenated over rods), and
    the rod-seconds analysed.  Each sampling interval's heads are computed once, each d_c's corner
    labels once (analysis.heads, Chamber.region), then every stay end rule on them.  A searched analysis
    field it does not compute (:data:`SCREENED_FIELDS`) is refused, by name, before any stay."""
    unknown = [f for f in SPACE.fields if f not in SCREENED_FIELDS]
    if unknown:
        raise ValueError(f"the screening computes its stays under {list(SCREENED_FIELDS)}; the searched analysis "
                         f"fields {unknown} (replicate.choices.SEARCHED_ANALYSIS) need their computation in "
                         "replicate.readings.screening.stays_grid")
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
                        taus[i].append(
                            events.corner_stays(fr["t"], corner, grid[i]["stay_end_rule"], grid[i]["min_exit_s"]).tau
                        )
    return [np.concatenate(t) if t else np.zeros(0) for t in taus], rod_s


def screen_row(
    cfg: dict, group: dict, cell: dict, runs: dict, a: dict, taus: list[np.ndarray], rod_s_main: float
) -> Screened:
    """One reading of a screening: the calibration numbers of analysis ``a`` of ``cell`` from its
    stays at every Pe of the sweep (``taus``, in the order of ``runs``), by the same code as Fig. 5."""
    rc = cfg["readings"]
    r, sc = rc["runs"], rc["screening"]
    calib, _ = claims(rc)
    names = list(runs)
    levels = [paper.value("E_tau_mean")]  # the calibration claim's level: the experiment's <tau> (37 s)
    # the screening keeps tau arrays only (no rod labels, no censored stays: replicate.fits.stays_of then
    # resamples stays as independent), with its own lighter resampling
    light = {"bootstrap_resamples": sc["bootstrap_resamples"], "stay_resamples": sc["bootstrap_resamples"]}
    m5 = evaluation.calibration(light, levels, names, runs, [{"stay_tau": t} for t in taus])
    s = score({"fig5": {"metrics": m5}}, calib, [])
    t13 = m5[f"mean_tau_Pe{r['Pe_main']:g}"]
    tau_main = taus[r["Pe"].index(r["Pe_main"])]
    rel = t13["se"] / t13["value"] if t13["value"] and t13["se"] is not None else math.inf
    n_long = int((tau_main >= cfg["analysis"]["tau_split_s"]).sum())
    return Screened(
        screening=group["screening"],
        cell=cell,
        cell_name=cell_name(cfg, cell),
        record_interval_s=record_interval(cell["dt_s"], r["frames_s"]),
        analysis={k: a[k] for k in SPACE.fields},
        stands_for=a["stands_for"],
        score=s,
        calibration=s["calibration"],
        tau_of_pe={f"{pe:g}": metric_numbers(m5[f"mean_tau_Pe{pe:g}"]) for pe in r["Pe"]},
        pe37=metric_numbers(m5.get("Pe_at_tau37")),
        rel_se_main=rel,
        n_stays_main=int(len(tau_main)),
        n_long_main=n_long,
        long_rate_main=n_long / rod_s_main if rod_s_main else 0.0,
        rod_s_main=rod_s_main,
        runs=names,
        topup_lanes=0,
    )


def stays_key(i: int, pe: float) -> str:
    return f"row{i}_pe{pe:g}"


def screen(cfg: dict, group: dict, loaded: dict, log=print) -> tuple[list[Screened], dict]:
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
            taus[e], rod_s[e] = stays_grid(runs[e], loaded[e], grid, burn)
        main = names[r["Pe"].index(r["Pe_main"])]
        for i, a in enumerate(grid):
            row = screen_row(cfg, group, cell, runs, a, [taus[e][i] for e in names], rod_s[main])
            if row.rel_se_main > rc["screening"]["max_rel_se"]:
                for pe, e in zip(r["Pe"], names):
                    kept[stays_key(len(rows), pe)] = taus[e][i]
            rows.append(row)
        log(
            f"{cell_name(cfg, cell)}: {len(grid)} analyses, "
            f"best calibration {min(x.calibration for x in rows[-len(grid) :]):.3g}"
        )
    return rows, kept


def extra_lanes(have: int, factor: float, safety: float, cap: int) -> int:
    """Rods to add to ``have`` rods so that an error falling as 1/sqrt(rods) falls by sqrt(factor)
    more, with ``safety``: ceil(have x factor x safety) - have, at least 1 and at most ``cap`` (also
    where the factor is unknown: no stay, no error estimate)."""
    if not math.isfinite(factor):
        return int(cap)
    return int(min(cap, max(1, math.ceil(have * factor * safety) - have)))


#: run names of the screening's top-up runs (fresh streams: a name of their own)
TOPUP_PREFIX = "rx"
#: most rods per shard of a top-up run (a shard's frames stay far below the 4 GiB limit; the shards
#: of one run are simulated as jobs of their own)
TOPUP_SHARD_LANES = 64


def topup_plan(cfg: dict, screened: list[Screened]) -> list[dict]:
    """The screening's second stage: every (screening, cell) with a reading whose se(<tau>)/<tau> at
    Pe_main exceeds ``screening.max_rel_se`` gets one more Pe_main run with fresh streams, its rods
    planned from the worst such reading (the se falls as 1/sqrt(rod-seconds): rods x
    (rel se / max_rel_se)^2 x topup_safety), at most ``topup_max_lanes`` and what
    ``topup_max_rod_steps`` allows (a cost bound: a coarse step's rod is cheap, so its cell may get
    up to topup_max_lanes rods, a fine step's a few hundred), in shards of at most
    :data:`TOPUP_SHARD_LANES` rods.  The readings within it keep their first-stage numbers."""
    rc = cfg["readings"]
    sc, r = rc["screening"], rc["runs"]
    worst: dict = {}  # (screening, cell name) -> (largest rel se above max_rel_se, the cell)
    for row in screened:
        k = (row.screening, row.cell_name)
        if row.rel_se_main > sc["max_rel_se"] and row.rel_se_main > worst.get(k, (0.0, None))[0]:
            worst[k] = (row.rel_se_main, row.cell)
    out = []
    sq, _ = square_and_circle(cfg)
    for (rep, name), (rel, cell) in sorted(worst.items(), key=lambda kv: kv[0]):
        rec = record_interval(cell["dt_s"], r["frames_s"])
        steps_per_rod = whole_frames(sc["shard_duration_s"], rec) / cell["dt_s"]
        cap = max(1, min(sc["topup_max_lanes"], int(sc["topup_max_rod_steps"] // steps_per_rod)))
        total = extra_lanes(sc["lanes"], (rel / sc["max_rel_se"]) ** 2, sc["topup_safety"], cap)
        n_shards = math.ceil(total / TOPUP_SHARD_LANES)
        lanes = math.ceil(total / n_shards)
        run = f"{TOPUP_PREFIX}{rep}-{name}-pe{r['Pe_main']:g}"
        spec = run_spec(
            cfg,
            name=run,
            chamber=sq,
            Pe=r["Pe_main"],
            model=model_of(cfg, cell),
            length_fluctuations=False,
            n_shards=n_shards,
            lanes=lanes,
            duration_s=sc["shard_duration_s"],
            record_interval_s=rec,
        )
        out.append(
            {
                "group": group_name(rep, cell["dt_s"]),
                "screening": rep,
                "cell_name": name,
                "worst_rel_se": rel,
                "lanes": lanes * n_shards,
                "run": run,
                "spec": spec,
            }
        )
    return out


def rescreen(
    cfg: dict, group: dict, rows: list[Screened], kept: dict, topups: list[dict], loaded: dict, log=print
) -> list[Screened]:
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
        if stays_key(i, r["Pe_main"]) in kept:
            todo.setdefault(row.cell_name, []).append(i)
    for name, ids in todo.items():
        t = by_cell[name]
        cell, runs = cells_of[name]
        grid = [dict(rows[i].analysis, stands_for=rows[i].stands_for) for i in ids]
        extra, rod_s = stays_grid(t["spec"], loaded[t["run"]], grid, burn)
        for j, i in enumerate(ids):
            taus = [kept[stays_key(i, pe)] for pe in r["Pe"]]
            k = r["Pe"].index(r["Pe_main"])
            taus[k] = np.concatenate([taus[k], extra[j]])
            row = screen_row(cfg, group, cell, runs, grid[j], taus, rows[i].rod_s_main + rod_s)
            out[i] = row.replace(topup_lanes=t["lanes"], rel_se_main_first=rows[i].rel_se_main,
                                 runs=rows[i].runs + [t["run"]])
        log(
            f"{name}: {len(ids)} readings topped up with {t['lanes']} rods; "
            f"largest rel se now {max(out[i].rel_se_main for i in ids):.1%}"
        )
    return out
