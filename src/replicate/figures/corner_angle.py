"""Beyond the paper (issue 14): how the corner's interior angle and the kind of noise set the trapping
time.  No paper numbers: the paper studies one angle (90 degrees) and concludes that "stochastic
fluctuations are critical for enabling escape from concave-corner traps".

Chambers.  Regular polygons of side ``side_mm`` with n = 3, 4, 5, 6, 8, 12 sides
(``geometry.regular_vertices``): every vertex is a concave corner of interior angle
alpha = (n - 2) 180/n = 60, 90, 108, 120, 135, 150 degrees.  Why equal sides, and why 40 mm: the
rod (l_r = 15 mm) meets a corner after running along one wall, and with equal sides that run is
the same for every alpha, so the corners are met at comparable rates; 40 mm is the paper's square
(n = 4 *is* the 40 mm square, and its runs are the main runs, reused), 2.7 rod lengths, so the rod
fits along any wall with room to spare and the corner regions (discs of d_c = 3 mm round each
vertex) are 40 mm apart.  The polygons grow with n (inradius 11.5 mm for the triangle, 74.6 mm for
the 12-gon), so the share of time in the corners is not comparable across alpha without the
corners' number and the chamber's size in mind; <tau> and tau_b are (they are per stay).

What is measured, per alpha and Pe (1, 13 and the Pe where our square's <tau> reaches the
experiment's 37 s), with the analysis of every other target (corner region d_c, any-exit stays,
1 s sampling): <tau> (bootstrap CI), the long-stay decay time tau_b (ML exponential of the stays
>= tau_split_s, as Fig. 9(d)), psi_c - psi_bis (psi_c from the corner's successive wall, as
``observables.corner_angle``; the bisector psi_bis = (pi - alpha)/2 is where the rod points along the
corner's bisector) with its mean and sd (block bootstrap), and the time share in the corners.

Geometry of the trap.  With the head at the vertex the tail is inside only while the heading e
lies in the reversed interior cone, psi_c in [pi/2 - alpha, pi/2] (width alpha); propulsion pushes
the head into the vertex, so the wall rule holds it there, while e lies in the vertex's normal cone,
psi_c in [0, pi - alpha] (width pi - alpha).  For alpha < 90 degrees every heading the tail allows
pushes into the vertex: no rotation frees the rod, only a translation of the head off the vertex.
For alpha > 90 degrees a rotation to the edge of the normal cone lets propulsion slide the head
along a wall.  90 degrees is the marginal case: the two cones coincide.  The point particle
(``replicate.pinning``: no rod, so no wall-induced turning) is pinned while its heading is in the
normal cone alone: the exact <T> = w^2/(12 D_r) (uniform start) and slowest decay 1/lambda_1 =
w^2/(pi^2 D_r), w = pi - alpha, are drawn beside the rod's <tau> and tau_b.

Which noise frees the rod.  At alpha = 90 degrees and Pe = 13: <tau> with D_t scaled by the factors
``noise.D_t_factors`` at the default D_r, and with D_r scaled by ``noise.D_r_factors`` at the default
D_t (factor 1 is the main run).  And rods started at the vertex on the bisector
(``dynamics.vertex_state``) with D_t = 0 and with the default D_t, at every alpha, followed from
t = 0 (no burn-in: the start is the point): the share of rods whose head has left the corner region
(farther than d_c from the vertex) within the run, and their first exit times.
"""
from __future__ import annotations

import math

import numpy as np

from .. import events, fits, geometry, observables, pinning, seeds
from ..fits import Estimate, across_shards, cluster_bootstrap, metric
from .context import MeasureContext

SECTION = "corners"
CAPTION = (
    "Beyond the paper, corner angle: regular polygons of side 40 mm with interior angle alpha = 60-150 deg. (a) <tau> "
    "and (b) the "
    "long-stay decay time tau_b against alpha at three Pe (dashed: the point particle's exact pinning time); (c) "
    "P(psi_c - psi_bis) "
    "at Pe = 13; (d) time share in the corners; (e) <tau> at 90 deg, Pe = 13, with D_t or D_r scaled; (f) rods started "
    "at the vertex "
    "with D_t = 0 (solid) and the default D_t (dashed): share still within d_c of it."
)
ANALYSED = ("angles", "noise_dt", "noise_dr")
FRAMES = ("vertex_dt0", "vertex_dt1")
#: tau_b is fitted only to at least this many stays >= tau_split_s; choice: below it the exponential
#: fit's CI is wider than the value (measured: 1 and 4 long stays at 108 and 135 deg)
MIN_TAIL_STAYS = 20
#: measure() sees every rod of a FRAMES run (a list of rods), not only its first
FRAMES_ALL_RODS = True
CONFIG_SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "required": [
        "sides",
        "side_mm",
        "square_chamber",
        "Pe",
        "lanes",
        "shard_duration_s",
        "record_interval_s",
        "noise",
        "vertex",
    ],
    "properties": {
        "sides": {"type": "array", "minItems": 1, "items": {"type": "integer", "minimum": 3}, "uniqueItems": True},
        "side_mm": {"type": "number", "exclusiveMinimum": 0},
        "square_chamber": {"type": "string"},
        "Pe": {"type": "array", "minItems": 1, "items": {"type": "number", "exclusiveMinimum": 0}},
        "lanes": {"type": "integer", "minimum": 1},
        "shard_duration_s": {"type": "array", "minItems": 1, "items": {"type": "number", "exclusiveMinimum": 0}},
        "record_interval_s": {"type": "number", "exclusiveMinimum": 0},
        "noise": {
            "type": "object",
            "additionalProperties": False,
            "required": ["Pe", "D_t_factors", "D_r_factors", "lanes", "shard_duration_s"],
            "properties": {
                "Pe": {"type": "number", "exclusiveMinimum": 0},
                "D_t_factors": {"type": "array", "items": {"type": "number", "minimum": 0}},
                "D_r_factors": {"type": "array", "items": {"type": "number", "exclusiveMinimum": 0}},
                "lanes": {"type": "integer", "minimum": 1},
                "shard_duration_s": {"type": "number", "exclusiveMinimum": 0},
            },
        },
        "vertex": {
            "type": "object",
            "additionalProperties": False,
            "required": ["Pe", "lanes", "duration_s", "record_interval_s"],
            "properties": {
                "Pe": {"type": "number", "exclusiveMinimum": 0},
                "lanes": {"type": "integer", "minimum": 1},
                "duration_s": {"type": "number", "exclusiveMinimum": 0},
                "record_interval_s": {"type": "number", "exclusiveMinimum": 0},
            },
        },
    },
}


def alpha_deg(n: int) -> float:
    """Interior angle (degrees) of the regular n-gon."""
    return 180.0 * (n - 2) / n


def chamber_spec(cfg: dict, n: int) -> dict:
    """The n-gon of side side_mm as a chamber spec.  n = 4 is the config's ``square_chamber`` when
    that is the square of side side_mm (so the main runs are reused), else a square of its own."""
    t = cfg["targets"]["corner_angle"]
    if n == 4:
        sq = cfg["chambers"][t["square_chamber"]]
        if sq.get("shape") == "square" and sq.get("size_mm") == t["side_mm"]:
            return dict(sq)
    return {"shape": "polygon", "vertices": geometry.regular_vertices(n, t["side_mm"]).tolist()}


def default_D_t(cfg: dict, Pe: float) -> float:
    """D_t = D_r l_r^2 / 4 at Pe (Sec. IV B), D_r = v_r / (Pe l_r)."""
    m = cfg["model"]
    if m["D_t_mm2_s"] is not None:
        return float(m["D_t_mm2_s"])
    return m["v_r_mm_s"] / (Pe * m["l_r_mm"]) * m["l_r_mm"] ** 2 / 4.0


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``targets.corner_angle``: one duration per Pe, and a
    square_chamber that names a chamber."""
    t = cfg["targets"]["corner_angle"]
    key = "config key targets.corner_angle"
    msgs = []
    if len(t["shard_duration_s"]) != len(t["Pe"]):
        msgs.append(
            f"{key}.shard_duration_s: got {len(t['shard_duration_s'])} durations, allowed: one per Pe ({len(t['Pe'])})"
        )
    if t["square_chamber"] not in cfg["chambers"]:
        msgs.append(
            f"{key}.square_chamber: got {t['square_chamber']!r}, allowed: one of chambers: {sorted(cfg['chambers'])}"
        )
    return msgs


def runs(cfg: dict, add) -> dict:
    t = cfg["targets"]["corner_angle"]
    rec = t["record_interval_s"]
    angles = [add(f"ngon{n}_pe{pe:g}", chamber_spec(cfg, n), pe, None, False, 1, dur, rec, lanes=t["lanes"])
              for pe, dur in zip(t["Pe"], t["shard_duration_s"]) for n in t["sides"]]
    nz = t["noise"]
    sq = chamber_spec(cfg, 4)
    pe0 = nz["Pe"]
    main = add(f"ngon4_pe{pe0:g}", sq, pe0, None, False, 1, nz["shard_duration_s"], rec, lanes=nz["lanes"])
    d_t0 = default_D_t(cfg, pe0)

    def noise_run(tag, pe, D_t):
        return add(f"ngon4_pe{pe0:g}_{tag}", sq, pe, None, False, 1, nz["shard_duration_s"], rec, lanes=nz["lanes"],
                   model=dict(cfg["model"], D_t_mm2_s=D_t))

    noise_dt = [main if f == 1 else noise_run(f"Dt{f:g}x", pe0, f * d_t0) for f in nz["D_t_factors"]]
    noise_dr = [main if g == 1 else noise_run(f"Dr{g:g}x", pe0 / g, d_t0) for g in nz["D_r_factors"]]
    vx = t["vertex"]
    vertex = {}
    for tag, f in (("vertex_dt0", 0.0), ("vertex_dt1", 1.0)):
        vertex[tag] = [
            add(
                f"ngon{n}_vertex_pe{vx['Pe']:g}_Dt{f:g}x",
                chamber_spec(cfg, n),
                vx["Pe"],
                None,
                False,
                1,
                vx["duration_s"],
                vx["record_interval_s"],
                lanes=vx["lanes"],
                start="vertex",
                model=dict(cfg["model"], D_t_mm2_s=f * default_D_t(cfg, vx["Pe"])),
            )
            for n in t["sides"]
        ]
    return {"angles": angles, "noise_dt": noise_dt, "noise_dr": noise_dr, **vertex}


def point_pinning(alpha: float, D_r: float) -> tuple[float, float]:
    """The point particle's exact pinning time at a vertex of interior angle alpha (rad): mean from a
    uniform start in the normal cone and the slowest decay time 1/lambda_1 (``replicate.pinning``)."""
    return pinning.mean_pinning_time(alpha, D_r, start="uniform"), 1.0 / pinning.slowest_decay_rate(alpha, D_r)


def _exits(fr, vertex_xy, d_c: float) -> tuple[np.ndarray, np.ndarray]:
    """First time (s) each rod's head is farther than d_c from the vertex (NaN: never), and the share
    of rods still within d_c at each frame."""
    rods = []
    for lane in fr:
        e = observables.axis_of(lane["theta"])
        rods.append(lane["centre"] + 0.5 * lane["length"][:, None] * e)
    head = np.stack(rods, 1)  # (F, L, 2)
    d = np.hypot(head[..., 0] - vertex_xy[0], head[..., 1] - vertex_xy[1])
    out = d > d_c
    left = out.any(0)
    t = fr[0]["t"]
    first = np.where(left, t[np.argmax(out, axis=0)], np.nan)
    still = (np.cumsum(out, axis=0) == 0).mean(1)
    return first, still


def _left_share(first: np.ndarray, duration: float) -> Estimate:
    from scipy import stats

    k, n = int(np.isfinite(first).sum()), len(first)
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    p = k / n
    return Estimate(
        p,
        math.sqrt(p * (1 - p) / n),
        float(ci.low),
        float(ci.high),
        n,
        "",
        f"{k} of {n} rods started at the vertex left the corner region within {duration:g} s; Wilson 95 % CI",
    )


def _first_exit(first: np.ndarray, seed: int, B: int) -> Estimate:
    if not np.all(np.isfinite(first)):
        k = int(np.isfinite(first).sum())
        return Estimate(
            math.nan,
            math.nan,
            math.nan,
            math.nan,
            len(first),
            "s",
            f"not measurable: {len(first) - k} of {len(first)} rods never left within the run (a lower bound only)",
        )
    return fits.bootstrap_mean(first, seed=seed, unit="s", n_resamples=B)


def _stay_metrics(metrics: dict, plot: dict, an: dict, exps: dict, tag: str, name: str, a: dict, k: int, what: str):
    """<tau>, the censored count, tau_b and the corner share of one run (its analysis ``a``), into
    ``metrics`` and ``plot`` under ``tag``."""
    B = an["bootstrap_resamples"]
    split = an["tau_split_s"]
    tau = a["stay_tau"]
    cens = int(np.sum(a["censored"]))
    spec = exps[name]
    rods = spec["n_shards"] * spec["lanes"]
    analysed = spec["shard_duration_s"] - spec["burn_in_s"]
    if len(tau):
        est = fits.bootstrap_mean(
            tau, seed=seeds.analysis_seed("corner_angle.bootstrap", k), unit="s", n_resamples=B
        )
    else:  # no stay ended inside the runs: only a lower bound
        est = Estimate(
            math.nan,
            math.nan,
            math.nan,
            math.nan,
            0,
            "s",
            f"not measurable: no completed stay; {cens} stays censored, so <tau> exceeds ~{analysed:g} s (the "
            "analysed time per rod)",
        )
    metrics[f"mean_tau_{tag}"] = metric(
        est, f"<tau>, {what} ({cens} stays censored at the runs' ends, not counted)"
    )
    plot[f"lower_bound_{tag}"] = np.array(analysed if not len(tau) and cens else np.nan)
    metrics[f"censored_stays_{tag}"] = metric(
        Estimate(
            float(cens),
            math.nan,
            math.nan,
            math.nan,
            rods,
            "",
            f"corner stays running at the start or the end of a rod's analysed {analysed:g} s (a count over {rods} "
            "rods: "
            "no error estimate)",
        ),
        f"stays cut by the ends of the runs, {what}",
    )
    long = int(np.sum(tau >= split))
    if long >= MIN_TAIL_STAYS:
        sp = fits.split_exponential(
            tau, split, method=an["tau_fit"], bin_width=an["tau_bin_s"], step=an["sample_interval_s"]
        )
        tb = sp["tau_b"]
    else:
        tb = Estimate(math.nan, math.nan, math.nan, math.nan, long, "s",
                      f"not measurable: {long} stays >= {split:g} s, fewer than MIN_TAIL_STAYS = {MIN_TAIL_STAYS}")
    metrics[f"tau_b_{tag}"] = metric(tb, f"decay time of P(tau) over tau >= {split:g} s by {an['tau_fit']}, {what}")
    rc = a["region_counts"]
    metrics[f"corner_fraction_{tag}"] = metric(
        across_shards(
            rc[:, geometry.REGION_CORNER] / rc.sum(1), "", "fraction of samples with the head in a corner region"
        ),
        f"time share in the corners, {what}",
    )


def _vertex_metrics(ctx: MeasureContext, F: dict, sides, metrics: dict, plot: dict):
    """The rods started at the vertex (with and without D_t): the share that left the corner region
    and the mean first exit time, into ``metrics`` and ``plot``."""
    an, exps, t = ctx.analysis, ctx.experiments, ctx.target_config
    B = an["bootstrap_resamples"]
    vx = t["vertex"]
    for role in FRAMES:
        still = []
        for k, (n, name, fr) in enumerate(zip(sides, ctx.roles[role], F[role])):
            ch = geometry.from_spec(exps[name]["chamber"])
            al = alpha_deg(n)
            first, s = _exits(fr, ch.vertices[ch.corners[0]], an["d_c_mm"])
            tag = f"a{al:g}_{'Dt0' if role == 'vertex_dt0' else 'Dt1x'}"
            dt_rule = "D_t = 0" if role == "vertex_dt0" else "default D_t"
            what = f"rods started at the vertex, alpha = {al:g} deg, Pe = {vx['Pe']:g}, {dt_rule}"
            metrics[f"left_share_{tag}"] = metric(
                _left_share(first, vx["duration_s"]), f"share that left the corner region, {what}"
            )
            metrics[f"first_exit_{tag}"] = metric(
                _first_exit(
                    first, seeds.analysis_seed("corner_angle.exit", k + (100 if role == "vertex_dt1" else 0)), B
                ),
                f"mean first exit time from the corner region, {what}",
            )
            still.append(s)
        plot[f"still_{role}"] = np.array(still)
        plot["t_vertex"] = fr[0]["t"]


def measure(ctx: MeasureContext, A, F):
    an = ctx.analysis
    t = ctx.target_config
    exps = ctx.experiments
    metrics, plot = {}, {}
    sides, pes = t["sides"], t["Pe"]
    alphas = np.array([alpha_deg(n) for n in sides])
    plot["alpha_deg"] = alphas
    plot["Pe"] = np.array(pes, dtype=float)
    bins_psi = np.arange(-np.pi, np.pi + 1e-9, an["psi_bin_rad"])
    plot["bins_psi"] = bins_psi

    for k, name in enumerate(ctx.roles["angles"]):
        n = sides[k % len(sides)]
        pe = pes[k // len(sides)]
        al = alpha_deg(n)
        a = A["angles"][k]
        tag = f"a{al:g}_Pe{pe:g}"
        what = f"alpha = {al:g} deg, Pe = {pe:g}"
        _stay_metrics(metrics, plot, an, exps, tag, name, a, k, what)
        bis = 0.5 * (math.pi - math.radians(al))
        off, stay = a["psic_value"] - bis, a["psic_stay"]
        block = events.stay_blocks(a, an["block_s"])[stay] if len(stay) else stay
        metrics[f"psi_c_offset_mean_{tag}"] = metric(
            cluster_bootstrap(
                off,
                block,
                "mean",
                "rad",
                f"sample mean of psi_c - (pi - alpha)/2 in corner stays (blocks of {an['block_s']:g} s)",
                seeds.analysis_seed("corner_angle.psi", k),
            ),
            f"mean of psi_c - psi_bis (psi_bis = (pi - alpha)/2, the bisector), {what}",
        )
        metrics[f"psi_c_sd_{tag}"] = metric(
            cluster_bootstrap(
                off,
                block,
                "sd",
                "rad",
                f"sample sd of psi_c in corner stays (blocks of {an['block_s']:g} s)",
                seeds.analysis_seed("corner_angle.psi", 100 + k),
            ),
            f"sd of psi_c, {what}",
        )
        h, _ = np.histogram(off, bins=bins_psi, density=True) if len(off) else (np.zeros(len(bins_psi) - 1), None)
        plot[f"Ppsic_{tag}"] = h
        D_r = exps[name]["model"]["D_r"]
        plot[f"point_{tag}"] = np.array(point_pinning(math.radians(al), D_r))

    for role, factors, label in (
        ("noise_dt", t["noise"]["D_t_factors"], "D_t"),
        ("noise_dr", t["noise"]["D_r_factors"], "D_r"),
    ):
        for j, (f, name, a) in enumerate(zip(factors, ctx.roles[role], A[role])):
            m = exps[name]["model"]
            tag = f"{label}{f:g}x"
            _stay_metrics(
                metrics,
                plot,
                an,
                exps,
                tag,
                name,
                a,
                1000 + 100 * (role == "noise_dr") + j,
                f"alpha = 90 deg, {label} x {f:g} (D_t = {m['D_t'] if m['D_t'] is not None else 'D_r l_r^2/4'} mm^2/s, "
                f"D_r = {m['D_r']:.4g} 1/s)",
            )
        plot[f"factors_{label}"] = np.array(factors, dtype=float)

    _vertex_metrics(ctx, F, sides, metrics, plot)
    return metrics, plot
