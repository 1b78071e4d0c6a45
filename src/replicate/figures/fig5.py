"""Fig. 5: mean corner trapping time <tau> against the Peclet number in the 40 mm square, and the Pe
at which it reaches the experiment's 37 +- 8 s (Sec. simmodel, corner trapping)."""
from __future__ import annotations

import numpy as np

from .. import fits, paper, plotting, seeds
from ..fits import metric

SECTION = "diffusion"
CAPTION = ("Fig. 5: mean corner trapping time vs Pe in the 40 mm square with 95 % CIs; the experiment's 37 +- 8 s band and the paper's "
           "Pe ~ 13; our crossing of 37 s.")
ANALYSED = ("sweep",)
FRAMES = ()
PAPER = ("S_tau_pe13", "S_pe_at_37s", "E_tau_mean")


def sweep(cfg: dict, add, pes) -> list:
    """The square runs at the Peclet numbers ``pes`` (targets.fig5's durations and layout)."""
    f5 = cfg["targets"]["fig5"]
    d5 = f5["shard_duration_s"]
    d5 = d5 if isinstance(d5, list) else [d5] * len(f5["Pe"])
    d5_of = dict(zip(f5["Pe"], d5))
    sq = cfg["chambers"][f5["chamber"]]
    return [add(f"sweep_pe{pe:g}", sq, pe, None, False, f5["n_shards"], d5_of.get(pe, max(d5)), f5["record_interval_s"], lanes=f5["lanes"])
            for pe in pes]


def runs(cfg: dict, add) -> dict:
    return {"sweep": sweep(cfg, add, cfg["targets"]["fig5"]["Pe"])}


def measure(p, A, F):
    pes, means, lo, hi, ns = [], [], [], [], []
    reps = []
    B = p["analysis"]["bootstrap_resamples"]
    metrics = {}
    for i, (name, a) in enumerate(zip(p["roles"]["sweep"], A["sweep"])):
        spec = p["experiments"][name]
        tau = a["stay_tau"]
        est = fits.bootstrap_mean(tau, seed=seeds.analysis_seed("fig5.bootstrap", i), unit="s", n_resamples=B)
        pes.append(spec["Pe"])
        means.append(est.value)
        lo.append(est.ci_low)
        hi.append(est.ci_high)
        ns.append(len(tau))
        rng = np.random.default_rng(seeds.analysis_seed("fig5.replicates", i))
        reps.append(fits.resampled_means(tau, min(B, 1000), rng))
        metrics[f"mean_tau_Pe{spec['Pe']:g}"] = metric(est, f"mean corner trapping time <tau> at Pe = {spec['Pe']:g}")
    reps = np.array(reps).T  # (B, n_pe)
    for level in p["target_config"]["levels_s"]:
        est = fits.level_crossing_estimate(np.array(pes), np.array(means), reps, level, unit="")
        metrics[f"Pe_at_tau{level:g}"] = metric(est, f"Pe at which <tau> first reaches {level:g} s (linear interpolation; CI from bootstrap "
                                                "replicates of every <tau>)")
    plot = {"Pe": np.array(pes), "mean": np.array(means), "ci_low": np.array(lo), "ci_high": np.array(hi), "n": np.array(ns)}
    return metrics, plot


def draw(d, m):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(7.4, 3.6))
    tau, pm, pe = paper.value("E_tau_mean"), paper.spread("E_tau_mean"), paper.value("S_pe_at_37s")
    ax.axhspan(tau - pm, tau + pm, **plotting.BAND, label=f"paper (experiment) {tau:g} $\\pm$ {pm:g} s")
    ax.axhline(tau, **plotting.PAPER_STYLE)
    ax.axvline(pe, color="tab:red", ls=":", lw=1, label=f"paper: match at Pe $\\approx$ {pe:g}")
    ax.errorbar(d["Pe"], d["mean"], yerr=[d["mean"] - d["ci_low"], d["ci_high"] - d["mean"]], fmt="o-", color="k", ms=4,
                label=r"SPR $\langle\tau\rangle$ (95 % CI)")
    pe37 = plotting.value(m, "Pe_at_tau37")
    if pe37 is not None:
        mm = m["metrics"]["Pe_at_tau37"]
        hi = mm["ci_high"] if mm["ci_high"] is not None else float("inf")
        ax.axvline(pe37, color="tab:blue", lw=1, label=f"replica: 37 s at Pe = {pe37:.3g} [{mm['ci_low']:.3g}, {hi:.3g}]")
    ax.set(xscale="log", yscale="log", xlabel="Péclet number Pe", ylabel=r"mean trapping time $\langle\tau\rangle$ (s)",
           title="Fig. 5 replica: 40 mm square")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))  # beside the axes: the band spans them
    return fig
