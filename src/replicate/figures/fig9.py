"""Fig. 9(b,d,e,f): corner orientation P(psi_c) with Gaussian fits, trapping times P(tau) with split
exponential fits, tau against the entry angle, and P(psi_c) of short and long stays, in the 40 mm
square at Pe = 13, without and with length fluctuations (Sec. corner trapping, length fluctuations)."""
from __future__ import annotations

import numpy as np

from .. import fits, seeds
from ..fits import cluster_bootstrap, metric
from .context import DL_ROLES, MeasureContext, entry_schema

SECTION = "corners"
CAPTION = (
    "Fig. 9(b,d,e,f): P(psi_c) with Gaussian fits, P(tau) with split exponential fits, tau vs entry angle, "
    "and P(psi_c) split at tau = analysis.tau_split_s (the paper's 35 s), with the paper's fits."
)
ANALYSED = ("rigid", "fluct")
FRAMES = ()
#: what each role's run must be (replicate.figures.role_errors, checked before any job)
ROLE_NEEDS = {"rigid": {"shape": ("square",), "length_fluctuations": False},
              "fluct": {"shape": ("square",), "length_fluctuations": True}}
PAPER = (
    "S_psic_mean_dl0",
    "S_psic_sd_dl0",
    "S_psic_mean_dl36",
    "S_psic_sd_dl36",
    "S_tau_a_dl0",
    "S_tau_b_dl0",
    "S_tau_a_dl36",
    "S_tau_b_dl36",
    "S_short_mu1",
    "S_short_mu2",
    "S_short_sd1",
    "S_long_mean",
    "S_long_sd",
    "E_psic_mean",
    "E_psic_sd",
    "E_tau_a",
    "E_tau_b",
)
#: metric suffix of each role (the names the paper's claims refer to)
TAGS = {"rigid": "Dl0", "fluct": "Dl3.6"}
#: half-width (rad) of the window at pi/4 in which the short stays' P(psi_c) is measured; choice:
#: one bin of the paper's histograms (about 0.2 rad wide, Fig. 9(f))
BISECTOR_HALF_WIDTH = 0.1
#: half-width (rad) of the windows at the walls' directions (psi_c = 0 and pi/2) in which P(psi_c)'s edge
#: mass is measured: a shape statistic beside the fitted moments (equal moments can hide unequal shapes);
#: choice: the same one-bin width as BISECTOR_HALF_WIDTH
EDGE_HALF_WIDTH = 0.1


#: JSON schema of ``targets.fig9``
CONFIG_SCHEMA = entry_schema(
    roles=DL_ROLES,
)


def _edge_share(psic, block, pu, mean: float, sd: float, tag: str, seed: int) -> dict:
    """P(psi_c)'s mass within EDGE_HALF_WIDTH of 0 or pi/2 (the rod along either wall), ours with a
    cluster-bootstrap CI, and that of the Gaussian N(mean, sd) with our fitted moments (exact): a
    U-shaped P(psi_c) can share a Gaussian's mean and sd (Fig. 9(b) fits moments only)."""
    from scipy.stats import norm

    w = EDGE_HALF_WIDTH
    near = ((np.abs(psic) < w) | (np.abs(psic - np.pi / 2) < w)).astype(float)
    ours = cluster_bootstrap(near, block, "mean", "", f"share of psi_c samples within {w:g} rad of 0 or pi/2", seed,
                             kind=pu.kind, k=pu.k)
    outside = ((psic < 0) | (psic > np.pi / 2)).astype(float)
    out = cluster_bootstrap(outside, block, "mean", "", "share of psi_c samples outside [0, pi/2]", seed + 1,
                            kind=pu.kind, k=pu.k)
    g = np.nan
    if sd > 0:
        g = float(sum(norm.cdf(c + w, mean, sd) - norm.cdf(c - w, mean, sd) for c in (0.0, np.pi / 2)))
    return {
        f"psi_c_edge_share_{tag}": metric(ours, f"P(psi_c) mass within {w:g} rad of 0 or pi/2 ({tag})"),
        f"psi_c_outside_share_{tag}": metric(
            out, f"P(psi_c) mass outside [0, pi/2] ({tag}): the rod past either wall's direction (Fig. 9(b)'s range "
                 "is [-pi/2, pi])"),
        f"psi_c_edge_share_gauss_{tag}": metric(
            fits.exact(g, "", f"N(mean, sd) with this run's fitted psi_c moments, mass within {w:g} rad of 0 or pi/2"),
            f"the same mass for the Gaussian with our fitted mean and sd ({tag}); against psi_c_edge_share_{tag}",
        ),
    }


def runs(cfg: dict, add) -> dict:
    return dict(cfg["targets"]["fig9"]["roles"])


def _split_stays(a: dict, an: dict, psic, block, pu, tau, stay, split: float, bins_psi) -> tuple[dict, dict]:
    """The rigid run's stays split at ``split``: the two-normal mixture of the short stays' psi_c, the
    long stays' mean and sd, tau against the entry angle (Fig. 9(e)), the short stays' density at the
    bisector (Fig. 9(f)); metrics and plot data."""
    metrics, plot = {}, {}
    short = tau[stay] < split
    mix = fits.normal_mixture(
        psic[short],
        2,
        seed=seeds.analysis_seed("fig9.mixture"),
        n_boot=an.get("mixture_bootstrap", 100),
        clusters=block[short],
        kind=pu.kind,
    )
    for k2, v in mix.items():
        metrics[f"short_{k2}"] = metric(
            v,
            f"two-normal mixture (ML, sklearn) of psi_c in stays with tau < {split:g} s: {k2}; "
            f"bootstrap over the stays' units ({pu.describe()})",
        )
    lm = cluster_bootstrap(psic[~short], block[~short], "mean", "rad", "mean psi_c in stays with tau >= split",
                           seeds.analysis_seed("fig9.long_mean"), kind=pu.kind, k=pu.k)
    ls = cluster_bootstrap(psic[~short], block[~short], "sd", "rad", "sd of psi_c in stays with tau >= split",
                           seeds.analysis_seed("fig9.long_sd"), kind=pu.kind, k=pu.k)
    # Fig. 9(e): stays entering near the bisector last longer (rank correlation of tau with the
    # entry angle's distance from pi/4, over stays: independent, lag-1 correlation of log tau -0.02)
    far = np.abs(np.abs(a["stay_psi_ci"]) - np.pi / 4)
    metrics["tau_vs_entry_offset"] = metric(
        fits.spearman(
            tau, far, seeds.analysis_seed("fig9.entry"), n_resamples=min(an["bootstrap_resamples"], 500)
        ),
        "Spearman correlation of tau with | |psi_ci| - pi/4 | "
        "(paper Fig. 9(e): long stays enter near the bisector, short ones near the walls: negative)",
    )
    # Fig. 9(f): P(psi_c) of short stays at the bisector, relative to a uniform density on [0, pi/2]
    w = BISECTOR_HALF_WIDTH
    at_bisector = (np.abs(psic[short] - np.pi / 4) < w) * (np.pi / 2) / (2 * w)
    metrics["short_density_at_bisector"] = metric(
        cluster_bootstrap(
            at_bisector,
            block[short],
            "mean",
            "",
            f"share of short-stay psi_c samples within {w:g} rad of pi/4, "
            f"divided by that of a uniform law on [0, pi/2] ({pu.describe()})",
            seeds.analysis_seed("fig9.bisector"),
            kind=pu.kind,
            k=pu.k,
        ),
        f"P(psi_c) of stays with tau < {split:g} s at pi/4, relative to uniform (paper Fig. 9(f): 'negligible')",
    )
    # Fig. 9(f) read otherwise (issue 49): the short stays' ENTRY angle at the bisector (the panel's angle read
    # as psi_ci rather than psi_c), and tau_b read as the plain mean of the stays >= split (for an exponential
    # tail past the split that mean is split + tau_b, so it is set against the paper's 58 s only as a reading)
    su = fits.units.stay_units(a)
    short_stay = tau < split  # per stay (``short`` is per psi_c sample)
    psi_ci = np.abs(np.asarray(a["stay_psi_ci"], float))
    entry_at_bisector = (np.abs(psi_ci[short_stay] - np.pi / 4) < w) * (np.pi / 2) / (2 * w)
    metrics["short_entry_density_at_bisector"] = metric(
        cluster_bootstrap(entry_at_bisector, su.of[short_stay], "mean", "",
                          f"share of stays with tau < {split:g} s entering within {w:g} rad of pi/4 (|psi_ci|), "
                          f"divided by that of a uniform law on [0, pi/2] ({su.describe()})",
                          seeds.analysis_seed("fig9.entry_bisector"), kind=su.kind, k=su.k),
        "alternative reading of Fig. 9(f): the short stays' entry angle |psi_ci| at pi/4, relative to uniform",
    )
    metrics["tau_long_mean"] = metric(
        cluster_bootstrap(tau[~short_stay], su.of[~short_stay], "mean", "s",
                          f"mean tau of the completed stays with tau >= {split:g} s ({su.describe()}; the stays "
                          "running at a rod's end left out)",
                          seeds.analysis_seed("fig9.long_tau"), kind=su.kind, k=su.k),
        f"alternative reading of tau_b: the mean of the stays >= {split:g} s (an exponential tail's split + tau_b)",
    )
    metrics["long_mean"] = metric(lm, f"mean psi_c of long stays (tau >= {split:g} s)")
    metrics["long_sd"] = metric(ls, f"sd of psi_c of long stays (tau >= {split:g} s)")
    plot["Ppsic_stays"] = {part: np.histogram(psic[sel], bins=bins_psi, density=True)[0]
                           for part, sel in (("short", short), ("long", ~short))}
    # the short stays' two-Gaussian mixture (rad; w1 its weight)
    plot["mix"] = {k: mix[k].value for k in ("mu1", "sd1", "mu2", "sd2", "w1")}
    plot["long_mean"] = lm.value  # the long stays' Gaussian (rad)
    plot["long_sd"] = ls.value
    rng = np.random.default_rng(seeds.analysis_seed("fig9.scatter"))
    pick = rng.choice(len(tau), size=min(len(tau), 8000), replace=False) if len(tau) else np.zeros(0, int)
    plot["scatter_tau"], plot["scatter_psi_ci"] = tau[pick], np.abs(a["stay_psi_ci"][pick])
    return metrics, plot


def measure(ctx: MeasureContext, analyses, frames):
    an = ctx.analysis
    split = an["tau_split_s"]
    # read by replicate.drawings.fig9.Plot: by run tag, the histograms and the drawn fits
    metrics = {}
    plot = {k: {} for k in ("Ppsic", "Ptau", "bins_tau", "psi_c_mean_fit", "psi_c_sd_fit", "tau_a_fit", "tau_b_fit")}
    # one set of P(psi_c) bins for both panels, the paper's range [-pi/2, pi] extended by whole bins until
    # every sample of either run is in one (np.histogram drops the rest without a word)
    bins_psi = fits.covering_edges(-np.pi / 2, np.pi, an["psi_bin_rad"],
                                   np.concatenate([np.asarray(analyses[r]["psic_value"], float) for r in TAGS]))
    for role, tag in TAGS.items():
        a = analyses[role]
        psic, stay = a["psic_value"], a["psic_stay"]
        tau = a["stay_tau"]
        pu = fits.units.psic_units(a)  # resampling units of the psi_c samples: their stays' rods or blocks
        block = pu.of[stay] if len(stay) else np.asarray(stay, np.int64)
        seed = seeds.analysis_seed(f"fig9.{role}")
        if an["psi_fit"] == "moments":
            mean = cluster_bootstrap(
                psic,
                block,
                "mean",
                "rad",
                f"sample mean of psi_c in corner stays ({pu.describe()})",
                seed,
                kind=pu.kind,
                k=pu.k,
            )
            sd = cluster_bootstrap(
                psic,
                block,
                "sd",
                "rad",
                f"sample sd of psi_c in corner stays ({pu.describe()})",
                seeds.analysis_seed(f"fig9.{role}", 100),
                kind=pu.kind,
                k=pu.k,
            )
        else:
            g = fits.gaussian_fit_lsq(psic, an["psi_bin_rad"])
            mean, sd = g["mean"], g["sd"]
        metrics[f"psi_c_mean_{tag}"] = metric(mean, f"mean of P(psi_c), Gaussian fit by {an['psi_fit']} ({tag})")
        metrics[f"psi_c_sd_{tag}"] = metric(sd, f"sd of P(psi_c), Gaussian fit by {an['psi_fit']} ({tag})")
        lsq = fits.gaussian_fit_lsq(psic, an["psi_bin_rad"])
        metrics[f"psi_c_mean_lsq_{tag}"] = metric(
            lsq["mean"],
            f"mean of P(psi_c), least-squares Gaussian fit to the histogram ({tag}); samples correlated within stays: "
            "se optimistic",
        )
        metrics[f"psi_c_sd_lsq_{tag}"] = metric(
            lsq["sd"], f"sd of P(psi_c), least-squares Gaussian fit ({tag}); se optimistic"
        )
        metrics.update(_edge_share(psic, block, pu, mean.value, sd.value, tag,
                                   seeds.analysis_seed(f"fig9.{role}", 200)))
        # tau is a whole number of samples: the ML fits use the lattice likelihood (fits.exp_mean_lattice)
        se_kw = {"bin_width": an["tau_bin_s"], "step": an["sample_interval_s"]}
        stays = fits.stays_of(a)
        # ML: the lattice fits with the stays running at a run's end kept as censored, CIs from
        # resampling whole rods, and each piece's goodness of fit (fits.survival)
        ml = fits.split_exponential_censored(stays, split=split, step=an["sample_interval_s"],
                                             bin_width=an["tau_bin_s"], n_resamples=an["stay_resamples"])
        sp = ml if an["tau_fit"] == "ml" else fits.split_exponential(tau, split, method=an["tau_fit"], **se_kw)
        for piece in ("a", "b"):
            metrics[f"tau_{piece}_gof_p_{tag}"] = metric(
                ml[f"gof_{piece}"],
                f"goodness of fit of the exponential over tau {'<' if piece == 'a' else '>='} {split:g} s: "
                f"Pearson chi^2 p-value ({tag}; small: P(tau) is not exponential there)",
            )
        metrics[f"tau_a_{tag}"] = metric(
            sp["tau_a"], f"exponential mean of P(tau) over tau < {split:g} s by {an['tau_fit']} ({tag})"
        )
        metrics[f"tau_b_{tag}"] = metric(
            sp["tau_b"], f"exponential mean of P(tau) over tau >= {split:g} s by {an['tau_fit']} ({tag})"
        )
        for meth in ("ml", "loglinear"):  # both methods always reported, whichever is the headline
            sp2 = ml if meth == "ml" else sp if meth == an["tau_fit"] else fits.split_exponential(
                tau, split, method=meth, **se_kw)
            metrics[f"tau_a_{meth}_{tag}"] = metric(sp2["tau_a"], f"tau_a by {meth} ({tag})")
            metrics[f"tau_b_{meth}_{tag}"] = metric(sp2["tau_b"], f"tau_b by {meth} ({tag})")
        metrics[f"mean_tau_{tag}"] = metric(
            fits.stay_mean(stays, unit="s", n_resamples=an["stay_resamples"]), f"<tau> ({tag})"
        )
        plot["Ppsic"][tag], _ = np.histogram(psic, bins=bins_psi, density=True)
        plot["bins_psi"] = bins_psi
        bins_tau = fits.covering_edges(0.0, 200.0, an["tau_bin_s"], tau)  # every stay in a bin (the 99.5th
        # percentile was the top before: up to 0.5 % of the stays, the longest, left out of P(tau))
        h, _ = np.histogram(tau, bins=bins_tau)
        plot["Ptau"][tag] = h / max(1, len(tau)) / an["tau_bin_s"]
        plot["bins_tau"][tag] = bins_tau
        # the drawn fits, by name: P(psi_c)'s Gaussian (rad) and P(tau)'s split exponentials (s)
        plot["psi_c_mean_fit"][tag] = metrics[f"psi_c_mean_{tag}"]["value"] or np.nan
        plot["psi_c_sd_fit"][tag] = metrics[f"psi_c_sd_{tag}"]["value"] or np.nan
        plot["tau_a_fit"][tag] = sp["tau_a"].value
        plot["tau_b_fit"][tag] = sp["tau_b"].value
        if role == "rigid":
            m2, p2 = _split_stays(a, an, psic, block, pu, tau, stay, split, bins_psi)
            metrics.update(m2)
            plot.update(p2)
    plot["split"] = split
    plot["edge_half_width"] = EDGE_HALF_WIDTH  # the window of the edge mass panel (b) notes (rad)
    # the chamber and Pe of the run, for the title (not a fixed "40 mm, Pe = 13")
    plot["side"] = float(analyses["rigid"]["side_mm"])
    plot["Pe"] = float(ctx.experiments[ctx.roles["rigid"]]["Pe"])
    return metrics, plot

