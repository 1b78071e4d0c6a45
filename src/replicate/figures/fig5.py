"""Fig. 5: mean corner trapping time <tau> against the Peclet number in the 40 mm square, and the Pe
at which it reaches the experiment's 37 +- 8 s (Sec. IV B, corner trapping)."""
from __future__ import annotations

import math

import numpy as np

from .. import fits
from ..base import multiple
from ..fits import Estimate, metric
from .context import MeasureContext, entry_schema

SECTION = "diffusion"
CAPTION = (
    "Fig. 5: mean corner trapping time vs Pe in the {square_mm} mm square with 95 % CIs; "
    "the experiment's 37 +- 8 s band and the paper's Pe ~ 13; "
    "our crossing of 37 s (interpolated in this figure's Pe sweep; "
    "the sensitivity study's mini sweep gives its own value).  "
    "(b) tau_a and tau_b of P(tau)'s split exponential fits at each Pe (tau < and >= 35 s, the same fits as Fig. 9), "
    "(c) tau_b / tau_a, with the paper's simulated values at Pe 13 (Fig. 9(d)): "
    "whether a shift of Pe gives the paper's P(tau), not only its <tau>."
)
ANALYSED = ("sweep",)
FRAMES = ()
#: what each role's run must be (replicate.figures.role_errors, checked before any job)
ROLE_NEEDS = {"sweep": {"shape": ("square",), "length_fluctuations": False}}  # corner stays of Fig. 5's square
PAPER = ("S_tau_pe13", "S_pe_at_37s", "E_tau_mean")


#: JSON schema of ``targets.fig5``
CONFIG_SCHEMA = entry_schema(
    Pe={"$ref": "#/definitions/pos_list"},
    levels_s={"$ref": "#/definitions/pos_list"},
    split_fits={"type": "boolean"},
    chamber={"type": "string"},
    n_shards={"$ref": "#/definitions/posint"},
    lanes={"type": "integer", "minimum": 1, "maximum": 4096},
    # one number, one per Pe, or BY_PE: each Pe's from durations_by_pe (:func:`durations`, issue 52)
    shard_duration_s={"oneOf": [{"$ref": "#/definitions/pos"}, {"$ref": "#/definitions/pos_values"},
                                {"const": "by_pe"}]},
    durations_by_pe={"type": "object", "additionalProperties": False, "required": ["Pe", "shard_duration_s"],
                     "properties": {"Pe": {"$ref": "#/definitions/pos_list"},
                                    "shard_duration_s": {"$ref": "#/definitions/pos_values"}}},
    record_interval_s={"$ref": "#/definitions/pos"},
)


#: the value of targets.fig5.shard_duration_s that takes each Pe's duration from targets.fig5.durations_by_pe
BY_PE = "by_pe"


def duration_at(table: dict, pe: float) -> float:
    """A rod's duration (s) at Péclet number ``pe`` by the rule of ``durations_by_pe`` (config.yaml, where the
    table's values are sized): the table's own value at a Pe it lists; between two of its Pe, interpolated
    linearly in log Pe and log duration; below its first Pe, the first duration (<tau> is short there: the
    rod-time that sets se(<tau>) is the floor); above its last, in proportion to Pe (the table's analysed
    rod-time grows ~ 700 s x Pe from Pe 20 on, as <tau> does)."""
    pes, ds = np.asarray(table["Pe"], float), np.asarray(table["shard_duration_s"], float)
    order = np.argsort(pes)
    pes, ds = pes[order], ds[order]
    if pe in pes:
        return float(ds[list(pes).index(pe)])
    if pe < pes[0]:
        return float(ds[0])
    if pe > pes[-1]:
        return float(np.ceil(ds[-1] * pe / pes[-1]))
    return float(np.ceil(np.exp(np.interp(np.log(pe), np.log(pes), np.log(ds)))))


def durations(f5: dict, pes) -> list[float]:
    """The duration of the run at each Pe of ``pes`` (``targets.fig5``): its one number, its list's value at
    that Pe of targets.fig5.Pe (a Pe the list does not name, fig7's say: the longest), or, where it is BY_PE,
    :func:`duration_at` of durations_by_pe (rounded up to whole frames of targets.fig5.record_interval_s at a Pe
    the table does not list), so that a new Pe list needs no durations by hand."""
    d5 = f5["shard_duration_s"]
    if d5 == BY_PE:
        table, rec = f5["durations_by_pe"], f5["record_interval_s"]
        # a Pe the table does not list: its rule's duration in whole frames (every run's length is, replicate.plan);
        # the table's own values as they are (a scenario's protocol makes them whole frames at its step)
        return [duration_at(table, pe) if pe in table["Pe"] else
                rec * math.ceil(duration_at(table, pe) / rec - 1e-9) for pe in pes]
    if not isinstance(d5, list):
        return [float(d5)] * len(pes)
    of = dict(zip(f5["Pe"], d5))
    return [float(of.get(pe, max(d5))) for pe in pes]


def sweep(cfg: dict, add, pes) -> list:
    """The square runs at the Peclet numbers ``pes`` (targets.fig5's durations and layout)."""
    f5 = cfg["targets"]["fig5"]
    sq = cfg["chambers"][f5["chamber"]]
    return [
        add(
            f"sweep_pe{pe:g}",
            chamber=sq,
            Pe=pe,
            length_fluctuations=False,
            n_shards=f5["n_shards"],
            duration_s=d,
            record_interval_s=f5["record_interval_s"],
            lanes=f5["lanes"],
        )
        for pe, d in zip(pes, durations(f5, pes))
    ]


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``targets.fig5``: one duration per Pe (or the table's, one per its Pe), and
    frames that the analysis's sampling interval is a whole number of."""
    f5 = cfg["targets"]["fig5"]
    d5 = f5["shard_duration_s"]
    msgs = []
    if isinstance(d5, list) and len(d5) != len(f5["Pe"]):
        msgs.append(
            f"config key targets.fig5.shard_duration_s: got {len(d5)} values, allowed: "
            f"one number, one per targets.fig5.Pe ({len(f5['Pe'])}), or {BY_PE!r} (each Pe's from "
            "targets.fig5.durations_by_pe, by its rule: no durations by hand)"
        )
    table = f5.get("durations_by_pe")
    if d5 == BY_PE and not table:
        msgs.append(f"config key targets.fig5.durations_by_pe: missing, allowed: the table {BY_PE!r} reads "
                    "(config.yaml states it)")
    elif table and (len(table["Pe"]) != len(table["shard_duration_s"]) or len(set(table["Pe"])) != len(table["Pe"])):
        msgs.append(f"config key targets.fig5.durations_by_pe: got {len(table['Pe'])} Pe and "
                    f"{len(table['shard_duration_s'])} durations, allowed: one duration per Pe, each Pe once")
    return msgs + record_interval_errors(cfg, "fig5")


def record_interval_errors(cfg: dict, target: str) -> list[str]:
    """``targets.<target>.record_interval_s`` divides ``analysis.sample_interval_s``."""
    ri, si = cfg["targets"][target]["record_interval_s"], cfg["analysis"]["sample_interval_s"]
    if not multiple(si, ri):
        return [
            f"config key targets.{target}.record_interval_s: got {ri!r}, allowed: "
            f"a divisor of analysis.sample_interval_s={si}"
        ]
    return []


def _split_at(an: dict, stays: tuple, pe: float, metrics: dict) -> list[float]:
    """tau_a, tau_b (the split exponential fits of P(tau), Fig. 9(c,d), by the same code as fig9:
    fits.split_exponential_censored) and tau_b/tau_a at one Pe of the sweep, written into ``metrics``;
    returns [value, ci_low, ci_high] of each for the plot.  Whether any Pe gives the paper's P(tau)
    (tau_a 15 s, tau_b 58 s at Pe 13), not only its <tau>: the miss of <tau> could be a shift of Pe.
    The ratio's se is the delta method on the two fits' rod-resampled se (the two pieces are disjoint
    stays; their correlation through shared rods is neglected), its CI +- 1.96 se."""
    split = an["tau_split_s"]
    ml = fits.split_exponential_censored(stays, split=split, step=an["sample_interval_s"], bin_width=an["tau_bin_s"],
                                         n_resamples=an["stay_resamples"])
    a, b = ml["tau_a"], ml["tau_b"]
    for key, est, what in (("tau_a", a, f"tau < {split:g} s"), ("tau_b", b, f"tau >= {split:g} s")):
        metrics[f"{key}_Pe{pe:g}"] = metric(est, f"exponential decay time of P(tau) over {what} at Pe = {pe:g} "
                                                 "(ML on the sampling lattice, censored stays kept, rod-resampled CI)")
    r = b.value / a.value if a.value and math.isfinite(a.value) and math.isfinite(b.value) else math.nan
    se = abs(r) * math.hypot(a.se / a.value, b.se / b.value) if math.isfinite(r) else math.nan
    ratio = Estimate(r, se, r - 1.96 * se, r + 1.96 * se, a.n, "",
                     "tau_b / tau_a; se by the delta method from the two fits' se (correlation neglected)", a.n_of,
                     units=min(a.units, b.units))
    metrics[f"tau_ratio_Pe{pe:g}"] = metric(ratio, f"tau_b / tau_a at Pe = {pe:g}")
    return [v for e in (a, b, ratio) for v in (e.value, e.ci_low, e.ci_high)]


def runs(cfg: dict, add) -> dict:
    return {"sweep": sweep(cfg, add, cfg["targets"]["fig5"]["Pe"])}


def measure(ctx: MeasureContext, analyses, frames):
    pes, means, lo, hi, ns = [], [], [], [], []
    reps, split, units = [], [], []
    R = ctx.analysis["stay_resamples"]  # rod resamples of every stay statistic (config analysis.stay_resamples)
    metrics = {}
    for i, (name, a) in enumerate(zip(ctx.roles["sweep"], analyses["sweep"])):
        spec = ctx.experiments[name]
        tau = a["stay_tau"]
        stays = fits.stays_of(a)
        # the one <tau> of these stays and its rod-resampled replicates, drawn once (fits.survival)
        est, replicates = fits.survival.stay_mean_and_replicates(stays, unit="s", n_resamples=R)
        pes.append(spec["Pe"])
        means.append(est.value)
        lo.append(est.ci_low)
        hi.append(est.ci_high)
        ns.append(len(tau))
        reps.append(replicates)
        units.append((est.units, stays.kind))
        metrics[f"mean_tau_Pe{spec['Pe']:g}"] = metric(est, f"mean corner trapping time <tau> at Pe = {spec['Pe']:g}")
        if ctx.target_config.get("split_fits"):  # the fig5 target only (not the screening's or study's contexts)
            split.append(_split_at(ctx.analysis, stays, spec["Pe"], metrics))
    reps = np.array(reps).T  # (R, n_pe)
    for level in ctx.target_config["levels_s"]:
        fewest = min(units) if units else (0, "rods")  # the interval rests on the sweep point with the fewest units
        est = fits.level_crossing_estimate(np.array(pes), np.array(means), reps, level, unit="", units=fewest[0],
                                           kind=fewest[1])
        metrics[f"Pe_at_tau{level:g}"] = metric(
            est,
            f"Pe at which <tau> first reaches {level:g} s "
            "(linear interpolation; CI from the rod-resampled replicates of every <tau>)",
        )
    plot = {
        "Pe": np.array(pes),
        "mean": np.array(means),
        "ci_low": np.array(lo),
        "ci_high": np.array(hi),
        "n": np.array(ns),
    }
    if split:  # tau_a, tau_b, tau_b/tau_a against Pe, each a (value, low, high) row per Pe: panels (b) and (c)
        plot["split"] = {key: np.array([row[3 * j:3 * j + 3] for row in split], float)
                         for j, key in enumerate(("tau_a", "tau_b", "ratio"))}
    # the chamber's side, for the title (the run's, not 40 mm)
    if analyses["sweep"] and "side_mm" in analyses["sweep"][0]:
        plot["side"] = float(analyses["sweep"][0]["side_mm"])
    return metrics, plot

