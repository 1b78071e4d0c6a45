"""Beyond the paper: how the corner's interior angle and the kind of noise set the trapping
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

Angles between 90 and 108 degrees (``apex_angles_deg``), which no regular polygon has: hexagons
with one corner of alpha and five of (720 - alpha)/5 = 122-126 degrees
(``geometry.apex_hexagon_vertices``), the two walls into the apex and their neighbours of side_mm.
Why a hexagon: a corner of alpha with every other corner >= 120 degrees needs at least six corners
(the interior angles of an n-gon sum to (n - 2) 180), so no kite or isosceles triangle can have it;
the hexagon is the smallest polygon that does, and its wall run into the apex is the regular
polygons'.  Only the apex's stays are analysed there (``trapping.at_corner``); 90 and 108 degrees
are in this family too, so the step's width is measured within one chamber shape.

What is measured, per alpha and Pe (1, 13, the Pe where our square's <tau> reaches the
experiment's 37 s, and 200), with the analysis of every other target (corner region d_c, any-exit stays,
1 s sampling): <tau> (bootstrap CI), the long-stay decay time tau_b (ML exponential of the stays
>= tau_split_s, as Fig. 9(d)), psi_c - psi_bis (psi_c from the corner's successive wall, as
``observables.corner_angle``; the bisector psi_bis = (pi - alpha)/2 is where the rod points along the
corner's bisector) with its mean and sd (block bootstrap), the time share in the corners (regular
polygons), and the trapping probability: the share of stays >= tau_split_s (Wilson interval).  At
Pe = 1 the stays last about one sample interval (1 s): <tau> there is the sampling floor, not a
property of the angle.

The arrival heading.  For every stay, psi_c at its first sample (the head just inside the corner
disc) against the bisector.  The vertex holds the rod while psi_c lies in its normal cone
[0, pi - alpha] (below); per alpha and Pe: the share of arrivals in that cone, the trapping
probability of arrivals in and outside it, and (``trapping.arrival_explained``) how much of the
fall of the trapping probability from 90 degrees the change of the arrivals alone would give.
The width of the step: the 20-80 % width of the fall of ln<tau> across the apex hexagons
(``trapping.transition_width``), per Pe.

Geometry of the trap.  With the head at the vertex the tail is inside only while the heading e
lies in the reversed interior cone, psi_c in [pi/2 - alpha, pi/2] (width alpha); propulsion pushes
the head into the vertex, so the wall rule holds it there, while e lies in the vertex's normal cone,
psi_c in [0, pi - alpha] (width pi - alpha).  For alpha < 90 degrees every heading the tail allows
pushes into the vertex: no rotation frees the rod, only a translation of the head off the vertex.
For alpha > 90 degrees a rotation to the edge of the normal cone lets propulsion slide the head
along a wall.  90 degrees is the marginal case: the two cones coincide.  The point particle
(``replicate.pinning``: no rod, so no wall-induced turning) is pinned while its heading is in the
normal cone alone: its exact <T> = w^2/(12 D_r) (uniform start), w = pi - alpha, is drawn in (a)
as a check of the wall code (``tests/test_pinning.py`` runs the engine's point particle against
it), not as a baseline for the rod, whose body turns it (at 108 degrees with D_t = 0 the rod stays
about 140 s, the point 22 s).

Which noise frees the rod.  At alpha = 90 degrees and Pe = 13: <tau> with D_t scaled by the factors
``noise.D_t_factors`` at the default D_r, and with D_r scaled by ``noise.D_r_factors`` at the default
D_t (factor 1 is the main run).  And rods started at the vertex on the bisector
(``dynamics.vertex_state``) with D_t = 0 and with the default D_t, at every alpha, followed from
t = 0 (no burn-in: the start is the point): the share of rods whose head has left the corner region
(farther than d_c from the vertex) within the run, their first exit times, and the heading's
diffusion while the head is within ``vertex.within_mm`` of the vertex: mean (d theta)^2 / (2 dt)
over consecutive frames, against D_r.  The escape without translational noise under every wall
rule, with enough rods for a rate, is the target ``corner_escapes``.
"""
from __future__ import annotations

import math

import numpy as np

from .. import fits, geometry, observables, pinning, seeds, trapping
from ..fits import Estimate, across_shards, cluster_bootstrap, metric
from .context import MeasureContext

SECTION = "corners"
#: the article figure draws (a), (e) and (g); corner_angle_si every panel (drawings.corner_angle)
SUPPLEMENT = True
CAPTION = (
    "Beyond the paper, corner angle (the article figure: panels (a), (e) and (g); corner_angle_si: every panel): "
    "regular polygons of side 40 mm (alpha = 60-150 deg, filled) and hexagons with one corner of alpha = 90-108 deg "
    "(open; that corner's stays only), at four Pe. (a) <tau>, "
    "(b) the long-stay decay time tau_b and (c) the trapping probability (stays >= 35 s) against alpha (dashed in "
    "(a): the point particle's exact pinning time, a check of the wall code, not a baseline for the rod); "
    "(d) time share in the corners; (e) the 20-80 % width of the fall of <tau> from 90 to 108 deg against Pe; "
    "(f) P(psi_c - psi_bis) and (g) the arrival heading at Pe = 13; (h) trapping against arrival heading at Pe = 60; "
    "(i) arrivals in the vertex's holding cone; "
    "(j) the share of the fall of (c) from 90 deg that the arrival heading explains; (k) <tau> at 90 deg, Pe = 13, "
    "with D_t or D_r scaled; (l) rods started at the vertex with D_t = 0 (solid) and the default D_t (dashed); "
    "(m) the heading's diffusion while the head sits at the vertex, over D_r.  "
    "At Pe = 1 the stays (~1.3 s) sit at the 1 s sampling floor: nothing is read from them about the angle."
)
ANALYSED = ("angles", "apex", "noise_dt", "noise_dr")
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
        "apex_angles_deg",
        "arrival_bin_deg",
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
        "apex_angles_deg": {
            "type": "array",
            "items": {"type": "number", "exclusiveMinimum": 60, "exclusiveMaximum": 120},
            "uniqueItems": True,
        },
        "arrival_bin_deg": {"type": "number", "exclusiveMinimum": 0, "maximum": 90},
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
            "required": ["Pe", "lanes", "duration_s", "record_interval_s", "within_mm"],
            "properties": {
                "Pe": {"type": "number", "exclusiveMinimum": 0},
                "lanes": {"type": "integer", "minimum": 1},
                "duration_s": {"type": "number", "exclusiveMinimum": 0},
                "record_interval_s": {"type": "number", "exclusiveMinimum": 0},
                "within_mm": {"type": "number", "exclusiveMinimum": 0},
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


def apex_spec(t: dict, alpha: float) -> dict:
    """The hexagon with one corner of ``alpha`` degrees (``geometry.apex_hexagon_vertices``), walls
    into it of side_mm."""
    return {"shape": "polygon", "vertices": np.round(geometry.apex_hexagon_vertices(alpha, t["side_mm"]), 9).tolist()}


def apex_corner(spec: dict, alpha: float) -> int:
    """Index (into ``Chamber.corners``) of the chamber's corner of interior angle ``alpha`` degrees."""
    ch = geometry.from_spec(spec)
    return int(np.argmin(np.abs(np.degrees(geometry.interior_angles(ch))[ch.corners] - alpha)))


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
    rigid = dict(length_fluctuations=False, n_shards=1, record_interval_s=rec)
    angles = [add(f"ngon{n}_pe{pe:g}", chamber=chamber_spec(cfg, n), Pe=pe, duration_s=dur, lanes=t["lanes"], **rigid)
              for pe, dur in zip(t["Pe"], t["shard_duration_s"]) for n in t["sides"]]
    apex = [
        add(f"apex{a:g}_pe{pe:g}", chamber=apex_spec(t, a), Pe=pe, duration_s=dur, lanes=t["lanes"], **rigid)
        for pe, dur in zip(t["Pe"], t["shard_duration_s"])
        for a in t["apex_angles_deg"]
    ]
    nz = t["noise"]
    sq = chamber_spec(cfg, 4)
    pe0 = nz["Pe"]
    # its own name: at a Pe of the angle sweep, "ngon4_pe<Pe>" is the sweep's run, of another duration
    noise = dict(rigid, chamber=sq, duration_s=nz["shard_duration_s"], lanes=nz["lanes"])
    main = add(f"ngon4_noise_pe{pe0:g}", Pe=pe0, **noise)
    d_t0 = default_D_t(cfg, pe0)

    def noise_run(tag, pe, D_t):
        return add(f"ngon4_pe{pe0:g}_{tag}", Pe=pe, model=dict(cfg["model"], D_t_mm2_s=D_t), **noise)

    noise_dt = [main if f == 1 else noise_run(f"Dt{f:g}x", pe0, f * d_t0) for f in nz["D_t_factors"]]
    noise_dr = [main if g == 1 else noise_run(f"Dr{g:g}x", pe0 / g, d_t0) for g in nz["D_r_factors"]]
    vx = t["vertex"]
    vertex = {}
    for tag, f in (("vertex_dt0", 0.0), ("vertex_dt1", 1.0)):
        vertex[tag] = [
            add(
                f"ngon{n}_vertex_pe{vx['Pe']:g}_Dt{f:g}x",
                chamber=chamber_spec(cfg, n),
                Pe=vx["Pe"],
                length_fluctuations=False,
                n_shards=1,
                duration_s=vx["duration_s"],
                record_interval_s=vx["record_interval_s"],
                lanes=vx["lanes"],
                start="vertex",
                model=dict(cfg["model"], D_t_mm2_s=f * default_D_t(cfg, vx["Pe"])),
            )
            for n in t["sides"]
        ]
    return {"angles": angles, "apex": apex, "noise_dt": noise_dt, "noise_dr": noise_dr, **vertex}


def point_pinning(alpha: float, D_r: float) -> tuple[float, float]:
    """The point particle's exact pinning time at a vertex of interior angle alpha (rad): mean from a
    uniform start in the normal cone and the slowest decay time 1/lambda_1 (``replicate.pinning``)."""
    return pinning.mean_pinning_time(alpha, D_r, start="uniform"), 1.0 / pinning.slowest_decay_rate(alpha, D_r)


def _left_share(first: np.ndarray, duration: float) -> Estimate:
    k, n = int(np.isfinite(first).sum()), len(first)
    return fits.wilson(k, n, "", f"rods started at the vertex left the corner region within {duration:g} s; "
                       "Wilson 95 % CI")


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
    split = an["tau_split_s"]
    tau = a["stay_tau"]
    cens = int(np.sum(a["censored"]))
    spec = exps[name]
    rods = spec["n_shards"] * spec["lanes"]
    analysed = spec["shard_duration_s"] - spec["burn_in_s"]
    if len(tau):
        est = fits.stay_mean(fits.stays_of(a), unit="s", n_resamples=an["stay_resamples"])  # one <tau> per run
    else:  # no stay ended inside the runs: only a lower bound
        est = Estimate(
            math.nan,
            math.nan,
            math.nan,
            math.nan,
            0,
            "s",
            f"not measurable: no completed stay; {cens} stays censored, "
            f"so <tau> exceeds ~{analysed:g} s (the analysed time per rod)",
        )
    metrics[f"mean_tau_{tag}"] = metric(
        est, f"<tau>, {what} (stays running at a run's end kept as right-censored; {cens} cut at either end)"
    )
    plot["lower_bound"][tag] = analysed if not len(tau) and cens else np.nan
    metrics[f"censored_stays_{tag}"] = metric(
        Estimate(
            float(cens),
            math.nan,
            math.nan,
            math.nan,
            rods,
            "",
            f"corner stays running at the start or the end of a rod's analysed {analysed:g} s "
            f"(a count over {rods} rods: no error estimate)",
        ),
        f"stays cut by the ends of the runs, {what}",
    )
    long = int(np.sum(tau >= split))
    if long >= MIN_TAIL_STAYS:
        if an["tau_fit"] == "ml":  # fig9's fit of the same stays: censored, rods resampled (fits.survival)
            sp = fits.split_exponential_censored(fits.stays_of(a), split=split, step=an["sample_interval_s"],
                                                 bin_width=an["tau_bin_s"], n_resamples=an["stay_resamples"])
        else:
            sp = fits.split_exponential(tau, split, method=an["tau_fit"], bin_width=an["tau_bin_s"])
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
            first, s = trapping.first_exits(fr, ch.vertices[ch.corners[0]], an["d_c_mm"])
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
            sq, rod = [], []
            for i, lane in enumerate(fr):
                head = lane["centre"] + 0.5 * lane["length"][:, None] * observables.axis_of(lane["theta"])
                d2, dt = trapping.vertex_heading_diffusion(lane["t"], lane["theta"], head,
                                                           ch.vertices[ch.corners[0]], vx["within_mm"])
                sq.append(d2 / (2 * dt))
                rod.append(np.full(len(d2), i))
            D_r = exps[name]["model"]["D_r"]
            D = cluster_bootstrap(
                np.concatenate(sq), np.concatenate(rod), "mean", "1/s",
                f"mean of (d theta)^2 / (2 dt) over frame pairs ({vx['record_interval_s']:g} s apart) "
                f"with the head within {vx['within_mm']:g} mm of the vertex in both; rods resampled",
                seeds.analysis_seed("corner_angle.vertex_heading", k + (100 if role == "vertex_dt1" else 0)),
                kind="rods", k=len(fr),
            )
            metrics[f"vertex_heading_D_{tag}"] = metric(D, f"heading diffusion at the vertex, {what}")
            metrics[f"vertex_heading_D_over_D_r_{tag}"] = metric(
                Estimate(D.value / D_r, D.se / D_r, D.ci_low / D_r, D.ci_high / D_r, D.n, "",
                         f"heading diffusion at the vertex / D_r = {D_r:.4g} 1/s; " + D.method, n_of=D.n_of,
                         units=D.units),
                f"heading diffusion at the vertex over the free D_r, {what}",
            )
        plot["still"][role] = np.array(still)
        plot["t_vertex"] = fr[0]["t"]


def _angle_metrics(ctx: MeasureContext, metrics: dict, plot: dict, name: str, a: dict, al: float, pe: float,
                   k: int, family: str):
    """Everything measured of one run at one angle: stays (``_stay_metrics``), psi_c in the stays, the
    arrival heading and the trapping probability, the point particle's law (a check of the wall code)."""
    an, exps, t = ctx.analysis, ctx.experiments, ctx.target_config
    tag = f"a{al:g}_Pe{pe:g}" if family == "ngon" else f"apex{al:g}_Pe{pe:g}"
    what = f"alpha = {al:g} deg, Pe = {pe:g}" + ("" if family == "ngon" else " (apex of the hexagon; its stays only)")
    seed_of = (lambda kind, i: seeds.analysis_seed(f"corner_angle.{kind}", i)) if family == "ngon" else (
        lambda kind, i: seeds.analysis_seed(f"corner_angle.apex_{kind}", i))
    _stay_metrics(metrics, plot, an, exps, tag, name, a, k, what)
    if family != "ngon":  # the region counts are the whole hexagon's, not its apex's
        metrics.pop(f"corner_fraction_{tag}")
    bis = 0.5 * (math.pi - math.radians(al))
    off, stay = a["psic_value"] - bis, a["psic_stay"]
    pu = fits.units.psic_units(a)  # resampling units of the psi_c samples: their stays' rods or blocks
    block = pu.of[stay] if len(stay) else np.asarray(stay, np.int64)
    for stat, i in (("mean", k), ("sd", 100 + k)):
        metrics[f"psi_c_{'offset_mean' if stat == 'mean' else 'sd'}_{tag}"] = metric(
            cluster_bootstrap(
                off, block, stat, "rad",
                f"sample {stat} of psi_c - (pi - alpha)/2 in corner stays ({pu.describe()})",
                seed_of("psi", i), kind=pu.kind, k=pu.k,
            ),
            f"{stat} of psi_c - psi_bis (psi_bis = (pi - alpha)/2, the bisector), {what}",
        )
    bins_psi = plot["bins_psi"]
    h, _ = np.histogram(off, bins=bins_psi, density=True) if len(off) else (np.zeros(len(bins_psi) - 1), None)
    plot["Ppsic"][tag] = h
    plot["point"][tag] = np.array(point_pinning(math.radians(al), exps[name]["model"]["D_r"]))
    # the arrival heading: psi_c at the stay's first sample; the vertex holds the rod while psi_c lies
    # in its normal cone [0, pi - alpha] (module docstring), so "in the cone" is where an arrival can stay
    split = an["tau_split_s"]
    tau, arr = np.asarray(a["stay_tau"]), np.asarray(a["stay_psi_ci"])
    in_cone = (arr >= 0.0) & (arr <= math.pi - math.radians(al))
    trapped = tau >= split
    metrics[f"trapped_share_{tag}"] = metric(trapping.trapped_share(tau, split),
                                             f"trapping probability (share of stays >= {split:g} s), {what}")
    metrics[f"arrival_in_cone_share_{tag}"] = metric(
        fits.wilson(int(in_cone.sum()), len(tau), "",
                        "stays arrived with psi_c in [0, pi - alpha]; Wilson 95 % CI"),
        f"share of arrivals with the heading in the vertex's holding cone, {what}",
    )
    for part, sel in (("in", in_cone), ("out", ~in_cone)):
        metrics[f"trapped_share_{part}_cone_{tag}"] = metric(
            fits.wilson(int(trapped[sel].sum()), int(sel.sum()), "",
                            f"stays arriving {part}side the holding cone lasted >= {split:g} s; Wilson 95 % CI"),
            f"trapping probability of arrivals {part}side the holding cone, {what}",
        )
    edges = np.radians(np.arange(-180.0, 180.0 + 1e-9, t["arrival_bin_deg"]))
    plot["bins_arrival"] = edges
    idx = np.clip(np.digitize(arr - bis, edges) - 1, 0, len(edges) - 2)
    n_bin = np.bincount(idx, minlength=len(edges) - 1)
    k_bin = np.bincount(idx, weights=trapped, minlength=len(edges) - 1)
    plot["arrival_n"][tag] = n_bin
    plot["arrival_trapped"][tag] = k_bin
    return {"n_in": int(in_cone.sum()), "k_in": int(trapped[in_cone].sum()), "n_out": int((~in_cone).sum()),
            "k_out": int(trapped[~in_cone].sum())}


def _explained(metrics: dict, counts: dict, pes, reference: float = 90.0):
    """Per family and Pe, the share of the fall of the trapping probability from the 90-degree corner
    that the arrival heading explains (``trapping.arrival_explained``), at every wider angle."""
    for (family, al, pe), c in counts.items():
        ref = counts.get((family, reference, pe))
        if ref is None or al <= reference:
            continue
        tag = f"a{al:g}_Pe{pe:g}" if family == "ngon" else f"apex{al:g}_Pe{pe:g}"
        j = list(pes).index(pe)
        metrics[f"arrival_explained_{tag}"] = metric(
            trapping.arrival_explained(ref, c, seeds.analysis_seed("corner_angle.explained", 100 * j + int(al))),
            f"share of the fall of the trapping probability from {reference:g} deg that the arrival heading explains, "
            f"alpha = {al:g} deg, Pe = {pe:g}" + ("" if family == "ngon" else " (apex hexagons)"),
        )


def measure(ctx: MeasureContext, analyses, frames):
    an = ctx.analysis
    t = ctx.target_config
    exps = ctx.experiments
    metrics = {}
    # read by replicate.drawings.corner_angle.Plot: by run tag (or vertex role, or noise coefficient)
    plot = {k: {} for k in ("lower_bound", "Ppsic", "point", "arrival_n", "arrival_trapped", "factors", "still")}
    sides, pes, apexes = t["sides"], t["Pe"], list(t["apex_angles_deg"])
    alphas = np.array([alpha_deg(n) for n in sides])
    plot["alpha_deg"] = alphas
    plot["apex_deg"] = np.array(apexes, dtype=float)
    plot["Pe"] = np.array(pes, dtype=float)
    plot["side_mm"] = float(t["side_mm"])  # the polygons' side, for the supplement's title (mm)
    # psi_c - psi_bis over the whole circle: every offset in a bin (a top edge at the last whole bin below pi,
    # 3.058 rad for 0.1-rad bins, left out the offsets above it)
    plot["bins_psi"] = fits.covering_edges(-np.pi, np.pi, an["psi_bin_rad"])
    counts = {}
    for k, name in enumerate(ctx.roles["angles"]):
        al, pe = alpha_deg(sides[k % len(sides)]), pes[k // len(sides)]
        counts[("ngon", al, pe)] = _angle_metrics(ctx, metrics, plot, name, analyses["angles"][k], al, pe, k, "ngon")
    for k, name in enumerate(ctx.roles["apex"]):
        al, pe = apexes[k % len(apexes)], pes[k // len(apexes)]
        a = trapping.at_corner(analyses["apex"][k], apex_corner(exps[name]["chamber"], al))
        counts[("apex", al, pe)] = _angle_metrics(ctx, metrics, plot, name, a, al, pe, k, "apex")
    _explained(metrics, counts, pes)
    if len(apexes) >= 3:  # the step's width, on the one chamber family that spans it
        for j, pe in enumerate(pes):
            v = [metrics[f"mean_tau_apex{al:g}_Pe{pe:g}"] for al in sorted(apexes)]
            y = [math.log(e["value"]) if e["value"] else math.nan for e in v]
            se = [e["se"] / e["value"] if e["value"] and e["se"] is not None else math.nan for e in v]
            metrics[f"transition_width_Pe{pe:g}"] = metric(
                trapping.transition_width(sorted(apexes), y, se, seed=seeds.analysis_seed("corner_angle.width", j)),
                f"width (deg) of the fall of <tau> between {min(apexes):g} and {max(apexes):g} deg, Pe = {pe:g}",
            )

    for role, factors, label in (
        ("noise_dt", t["noise"]["D_t_factors"], "D_t"),
        ("noise_dr", t["noise"]["D_r_factors"], "D_r"),
    ):
        for j, (f, name, a) in enumerate(zip(factors, ctx.roles[role], analyses[role])):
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
        plot["factors"][label] = np.array(factors, dtype=float)

    _vertex_metrics(ctx, frames, sides, metrics, plot)
    return metrics, plot
