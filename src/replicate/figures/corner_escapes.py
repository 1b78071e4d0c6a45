"""Beyond the paper: does a rod escape a 90-degree corner without translational noise, and
how fast, under every head-sliding realisation and wall rule?  No paper numbers: the paper says only
that "stochastic fluctuations are critical for enabling escape from concave-corner traps".

Runs.  ``lanes`` rods started at the vertex of the config's 40 mm square on the bisector
(``dynamics.vertex_state``), D_t = 0, at Pe = ``Pe``, followed ``duration_s`` from t = 0 (no burn-in:
the start is the point), under each sliding realisation (``model.sliding``: slide_excess, slide_all,
project) crossed with each wall rule (``model.wall_rule``: excess; zero_normal with either corner
normal, ``model.corner_normal``: vertex or per_wall): the nine readings of the wall the paper leaves
open (docs/model.md).  Each at the time steps ``dt_s``, to extrapolate to dt -> 0.  One more run with
the default D_t at the default rule and step, for comparison.

What is measured.  A rod has escaped when its head is first farther than d_c from the vertex
(``trapping.first_exits``, recorded every ``record_interval_s``).  Rods still in at the end are
right-censored: the escape rate is the exponential MLE lambda = escapes / total time at risk, with
its exact chi^2 interval (``trapping.escape_rate``), and 1/lambda the mean escape time; the
Kaplan-Meier survival is drawn beside the exponential to show how far a single rate describes it.
The rate at dt -> 0: a weighted straight-line fit of lambda against dt (weights 1/se^2, se from the
chi^2 interval's half-width, which stays finite with few escapes), its intercept and the intercept's
se from the fit's covariance (``numpy.polyfit(cov="unscaled")``: the se are taken as known).
"""
from __future__ import annotations

import math

import numpy as np

from .. import geometry, trapping
from ..fits import Estimate, metric
from .context import MeasureContext
from .corner_angle import default_D_t

SECTION = "corners"
CAPTION = (
    "Beyond the paper, escape without translational noise: "
    "rods started at the vertex of the 40 mm square with D_t = 0 under every head-sliding realisation and wall rule. "
    "(a) Kaplan-Meier survival in the corner region at the default dt "
    "(dashed: the exponential of the fitted rate; grey: the default D_t); (b) escape rate against dt, "
    "with the weighted straight line to dt = 0; (c) the mean escape time 1/rate at dt -> 0 per rule (95 % CI), "
    "against the default D_t's."
)
ANALYSED = ()
#: built by name only (snakemake --cores 2 corner_escapes): about 5 min of runs on 2 cores, the length of
#: all_figures itself; the scorecard includes it once built
IN_ALL_FIGURES = False
FRAMES = ("escapes", "default_Dt")
#: measure() sees every rod of a FRAMES run (a list of rods), not only its first
FRAMES_ALL_RODS = True
CONFIG_SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "required": ["chamber", "Pe", "lanes", "duration_s", "record_interval_s", "dt_s", "sliding", "walls",
                 "default_Dt_duration_s"],
    "properties": {
        "chamber": {"type": "string"},
        "Pe": {"type": "number", "exclusiveMinimum": 0},
        "lanes": {"type": "integer", "minimum": 2},
        "duration_s": {"type": "number", "exclusiveMinimum": 0},
        "record_interval_s": {"type": "number", "exclusiveMinimum": 0},
        "dt_s": {"type": "array", "minItems": 2, "uniqueItems": True,
                 "items": {"type": "number", "exclusiveMinimum": 0}},
        "sliding": {"type": "array", "minItems": 1, "uniqueItems": True,
                    "items": {"enum": ["slide_excess", "slide_all", "project"]}},
        "walls": {
            "type": "array",
            "minItems": 1,
            "items": {
                "type": "object",
                "additionalProperties": False,
                "required": ["wall_rule"],
                "properties": {"wall_rule": {"enum": ["excess", "zero_normal"]},
                               "corner_normal": {"enum": ["vertex", "per_wall"]}},
            },
        },
        "default_Dt_duration_s": {"type": "number", "exclusiveMinimum": 0},
    },
}


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``targets.corner_escapes``: a chamber that names a square."""
    t = cfg["targets"]["corner_escapes"]
    ch = cfg["chambers"].get(t["chamber"])
    if ch is None or ch.get("shape") != "square":
        return [f"config key targets.corner_escapes.chamber: got {t['chamber']!r}, allowed: "
                "one of the square chambers: "
                f"{sorted(k for k, v in cfg['chambers'].items() if v.get('shape') == 'square')}"]
    return []


def rules(t: dict) -> list[tuple[str, dict]]:
    """(tag, model overrides) of every rule: each sliding realisation with each wall rule."""
    out = []
    for sl in t["sliding"]:
        for w in t["walls"]:
            over = {"sliding": sl, "wall_rule": w["wall_rule"], "corner_normal": "vertex"}  # excess: no normal
            tag = f"{sl}_{w['wall_rule']}"
            if w["wall_rule"] == "zero_normal":
                over["corner_normal"] = w.get("corner_normal", "vertex")
                tag += f"_{over['corner_normal']}"
            out.append((tag, over))
    return out


def runs(cfg: dict, add) -> dict:
    t = cfg["targets"]["corner_escapes"]
    ch = cfg["chambers"][t["chamber"]]
    esc = [
        add(f"escape_{tag}_dt{dt:g}", chamber=ch, Pe=t["Pe"], length_fluctuations=False, n_shards=1,
            duration_s=t["duration_s"], record_interval_s=t["record_interval_s"], lanes=t["lanes"], start="vertex",
            model=dict(cfg["model"], D_t_mm2_s=0.0, dt_s=dt, **over))
        for tag, over in rules(t)
        for dt in t["dt_s"]
    ]
    dflt = add(f"escape_default_Dt_pe{t['Pe']:g}", chamber=ch, Pe=t["Pe"], length_fluctuations=False, n_shards=1,
               duration_s=t["default_Dt_duration_s"],
               record_interval_s=cfg["targets"]["corner_angle"]["vertex"]["record_interval_s"], lanes=t["lanes"],
               start="vertex", model=dict(cfg["model"], D_t_mm2_s=default_D_t(cfg, t["Pe"])))
    return {"escapes": esc, "default_Dt": dflt}


def _half_width_se(e: Estimate) -> float:
    return (e.ci_high - e.ci_low) / (2 * 1.96)


def extrapolate(dts, rates: list[Estimate]) -> tuple[Estimate, float]:
    """The escape rate at dt -> 0 (intercept of the weighted straight line through (dt, rate)) and the
    line's slope (1/s^2)."""
    x = np.asarray(dts, float)
    y = np.array([r.value for r in rates])
    se = np.array([_half_width_se(r) for r in rates])
    (slope, icpt), cov = np.polyfit(x, y, 1, w=1 / se, cov="unscaled")
    s = math.sqrt(cov[1, 1])
    chi2 = float(np.sum(((y - (icpt + slope * x)) / se) ** 2))
    return Estimate(float(icpt), s, float(icpt - 1.96 * s), float(icpt + 1.96 * s), sum(r.n for r in rates), "1/s",
                    f"intercept of the weighted line rate = a + b dt through dt = {', '.join(f'{d:g}' for d in x)} s "
                    "(weights 1/se^2, se the chi^2 CI's half-width); "
                    f"slope {slope:.3g} +- {math.sqrt(cov[0, 0]):.2g} 1/s^2; chi^2 = {chi2:.2g} on {len(x) - 2} dof; "
                    "normal 95 % CI"), float(slope)


def _mean_of(rate: Estimate, what: str) -> Estimate:
    lo, hi = rate.ci_low, rate.ci_high
    if not rate.value > 0:
        return Estimate(math.nan, math.nan, math.nan, math.nan, rate.n, "s", "not measurable: rate <= 0; " + what)
    return Estimate(1 / rate.value, rate.se / rate.value**2, 1 / hi, 1 / lo if lo > 0 else math.inf, rate.n, "s",
                    "1 / escape rate (CI: the rate's, inverted); " + what)


def measure(ctx: MeasureContext, analyses, frames):

    t, an, exps = ctx.target_config, ctx.analysis, ctx.experiments
    dts = list(t["dt_s"])
    # read by replicate.drawings.corner_escapes.Plot
    metrics = {}
    plot = {"dt_s": np.array(dts, float), "duration_s": t["duration_s"], "km_t": {}, "km_s": {}, "slope": {}}
    tags = []

    def escapes(name, fr, duration):
        ch = geometry.from_spec(exps[name]["chamber"])
        first, _ = trapping.first_exits(fr, ch.vertices[ch.corners[0]], an["d_c_mm"])
        return trapping.escape_rate(first, duration)

    for i, (tag, over) in enumerate(rules(t)):
        tags.append(tag)
        rates = []
        what = f"{over}, D_t = 0, {t['lanes']} rods from the vertex of the 90 deg corner, Pe = {t['Pe']:g}"
        for j, dt in enumerate(dts):
            k = i * len(dts) + j
            res = escapes(ctx.roles["escapes"][k], frames["escapes"][k], t["duration_s"])
            rates.append(res["rate"])
            metrics[f"escape_rate_{tag}_dt{dt:g}"] = metric(res["rate"], f"escape rate, dt = {dt:g} s, {what}")
            metrics[f"escape_mean_{tag}_dt{dt:g}"] = metric(res["mean"], f"mean escape time, dt = {dt:g} s, {what}")
            plot["km_t"][f"{tag}_dt{dt:g}"], plot["km_s"][f"{tag}_dt{dt:g}"] = res["km_t"], res["km_s"]
        r0, plot["slope"][tag] = extrapolate(dts, rates)
        metrics[f"escape_rate_{tag}_dt0"] = metric(r0, f"escape rate extrapolated to dt -> 0, {what}")
        metrics[f"escape_mean_{tag}_dt0"] = metric(_mean_of(r0, r0.method), f"mean escape time at dt -> 0, {what}")
    res = escapes(ctx.roles["default_Dt"], frames["default_Dt"], t["default_Dt_duration_s"])
    metrics["escape_rate_default_Dt"] = metric(res["rate"], "escape rate with the default D_t, default rule and dt")
    metrics["escape_mean_default_Dt"] = metric(res["mean"], "mean escape time, default D_t, default rule and dt")
    plot["km_t"]["default_Dt"], plot["km_s"]["default_Dt"] = res["km_t"], res["km_s"]
    plot["tags"] = np.array(tags)
    plot["default_dt_s"] = ctx.model["dt_s"]
    return metrics, plot
