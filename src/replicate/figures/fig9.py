"""Fig. 9(b,d,e,f): corner orientation P(psi_c) with Gaussian fits, trapping times P(tau) with split
exponential fits, tau against the entry angle, and P(psi_c) of short and long stays, in the 40 mm
square at Pe = 13, without and with length fluctuations (Sec. corner trapping, length fluctuations)."""
from __future__ import annotations

import numpy as np

from .. import events, fits, paper, plotting, seeds
from ..fits import cluster_bootstrap, metric

SECTION = "corners"
CAPTION = ("Fig. 9(b,d,e,f): P(psi_c) with Gaussian fits, P(tau) with split exponential fits, tau vs entry angle, and P(psi_c) split at "
           "tau = 35 s, with the paper's fits.")
ANALYSED = ("rigid", "fluct")
FRAMES = ()
PAPER = ("S_psic_mean_dl0", "S_psic_sd_dl0", "S_psic_mean_dl36", "S_psic_sd_dl36", "S_tau_a_dl0", "S_tau_b_dl0", "S_tau_a_dl36",
         "S_tau_b_dl36", "S_short_mu1", "S_short_mu2", "S_short_sd1", "S_long_mean", "S_long_sd", "E_psic_mean", "E_psic_sd",
         "E_tau_a", "E_tau_b")
#: metric suffix of each role (the names the paper's claims refer to)
TAGS = {"rigid": "Dl0", "fluct": "Dl3.6"}
#: half-width (rad) of the window at pi/4 in which the short stays' P(psi_c) is measured; choice:
#: one bin of the paper's histograms (about 0.2 rad wide, Fig. 9(f))
BISECTOR_HALF_WIDTH = 0.1


def runs(cfg: dict, add) -> dict:
    return dict(cfg["targets"]["fig9"]["roles"])


def measure(p, A, F):
    an = p["analysis"]
    split = an["tau_split_s"]
    metrics, plot = {}, {}
    for role, tag in TAGS.items():
        a = A[role]
        psic, stay = a["psic_value"], a["psic_stay"]
        tau = a["stay_tau"]
        block = events.stay_blocks(a, an["block_s"])[stay] if len(stay) else stay  # resampling unit of the psi_c samples
        seed = seeds.analysis_seed(f"fig9.{role}")
        if an["psi_fit"] == "moments":
            mean = cluster_bootstrap(psic, block, "mean", "rad", f"sample mean of psi_c in corner stays (blocks of {an['block_s']:g} s)", seed)
            sd = cluster_bootstrap(psic, block, "sd", "rad", f"sample sd of psi_c in corner stays (blocks of {an['block_s']:g} s)", seed + 100)
        else:
            g = fits.gaussian_fit_lsq(psic, an["psi_bin_rad"])
            mean, sd = g["mean"], g["sd"]
        metrics[f"psi_c_mean_{tag}"] = metric(mean, f"mean of P(psi_c), Gaussian fit by {an['psi_fit']} ({tag})")
        metrics[f"psi_c_sd_{tag}"] = metric(sd, f"sd of P(psi_c), Gaussian fit by {an['psi_fit']} ({tag})")
        lsq = fits.gaussian_fit_lsq(psic, an["psi_bin_rad"])
        metrics[f"psi_c_mean_lsq_{tag}"] = metric(lsq["mean"], f"mean of P(psi_c), least-squares Gaussian fit to the histogram ({tag}); samples "
                                                  "correlated within stays: se optimistic")
        metrics[f"psi_c_sd_lsq_{tag}"] = metric(lsq["sd"], f"sd of P(psi_c), least-squares Gaussian fit ({tag}); se optimistic")
        # tau is a whole number of samples: the ML fits use the lattice likelihood (fits.exp_mean_lattice)
        se_kw = {"bin_width": an["tau_bin_s"], "step": an["sample_interval_s"]}
        sp = fits.split_exponential(tau, split, method=an["tau_fit"], **se_kw)
        metrics[f"tau_a_{tag}"] = metric(sp["tau_a"], f"exponential mean of P(tau) over tau < {split:g} s by {an['tau_fit']} ({tag})")
        metrics[f"tau_b_{tag}"] = metric(sp["tau_b"], f"exponential mean of P(tau) over tau >= {split:g} s by {an['tau_fit']} ({tag})")
        for meth in ("ml", "loglinear"):  # both methods always reported, whichever is the headline
            sp2 = sp if meth == an["tau_fit"] else fits.split_exponential(tau, split, method=meth, **se_kw)
            metrics[f"tau_a_{meth}_{tag}"] = metric(sp2["tau_a"], f"tau_a by {meth} ({tag})")
            metrics[f"tau_b_{meth}_{tag}"] = metric(sp2["tau_b"], f"tau_b by {meth} ({tag})")
        metrics[f"mean_tau_{tag}"] = metric(fits.bootstrap_mean(tau, seed=seed, unit="s", n_resamples=an["bootstrap_resamples"]), f"<tau> ({tag})")
        bins_psi = np.arange(-np.pi / 2, np.pi + 1e-9, an["psi_bin_rad"])
        plot[f"Ppsic_{tag}"], _ = np.histogram(psic, bins=bins_psi, density=True)
        plot["bins_psi"] = bins_psi
        bins_tau = np.arange(0, max(200.0, np.percentile(tau, 99.5) if len(tau) else 200) + an["tau_bin_s"], an["tau_bin_s"])
        h, _ = np.histogram(tau, bins=bins_tau)
        plot[f"Ptau_{tag}"] = h / max(1, len(tau)) / an["tau_bin_s"]
        plot[f"bins_tau_{tag}"] = bins_tau
        plot[f"fit_{tag}"] = np.array([metrics[f"psi_c_mean_{tag}"]["value"] or np.nan, metrics[f"psi_c_sd_{tag}"]["value"] or np.nan,
                                       sp["tau_a"].value, sp["tau_b"].value])
        if role == "rigid":
            short = tau[stay] < split
            mix = fits.normal_mixture(psic[short], 2, seed=seeds.analysis_seed("fig9.mixture"), n_boot=an.get("mixture_bootstrap", 100),
                                      clusters=block[short])
            for k2, v in mix.items():
                metrics[f"short_{k2}"] = metric(v, f"two-normal mixture (ML, sklearn) of psi_c in stays with tau < {split:g} s: {k2}; bootstrap "
                                                "over blocks of stays")
            lm = cluster_bootstrap(psic[~short], block[~short], "mean", "rad", "mean psi_c in stays with tau >= split",
                                   seeds.analysis_seed("fig9.long_mean"))
            ls = cluster_bootstrap(psic[~short], block[~short], "sd", "rad", "sd of psi_c in stays with tau >= split",
                                   seeds.analysis_seed("fig9.long_sd"))
            # Fig. 9(e): stays entering near the bisector last longer (rank correlation of tau with the
            # entry angle's distance from pi/4, over stays: independent, lag-1 correlation of log tau -0.02)
            far = np.abs(np.abs(a["stay_psi_ci"]) - np.pi / 4)
            metrics["tau_vs_entry_offset"] = metric(
                fits.spearman(tau, far, seeds.analysis_seed("fig9.entry"), n_resamples=min(an["bootstrap_resamples"], 500)),
                "Spearman correlation of tau with | |psi_ci| - pi/4 | (paper Fig. 9(e): long stays enter near the bisector, short ones "
                "near the walls: negative)")
            # Fig. 9(f): P(psi_c) of short stays at the bisector, relative to a uniform density on [0, pi/2]
            w = BISECTOR_HALF_WIDTH
            at_bisector = (np.abs(psic[short] - np.pi / 4) < w) * (np.pi / 2) / (2 * w)
            metrics["short_density_at_bisector"] = metric(
                cluster_bootstrap(at_bisector, block[short], "mean", "", f"share of short-stay psi_c samples within {w:g} rad of pi/4, "
                                  f"divided by that of a uniform law on [0, pi/2] (blocks of {an['block_s']:g} s)", seeds.analysis_seed("fig9.bisector")),
                f"P(psi_c) of stays with tau < {split:g} s at pi/4, relative to uniform (paper Fig. 9(f): 'negligible')")
            metrics["long_mean"] = metric(lm, f"mean psi_c of long stays (tau >= {split:g} s)")
            metrics["long_sd"] = metric(ls, f"sd of psi_c of long stays (tau >= {split:g} s)")
            plot["Ppsic_short"], _ = np.histogram(psic[short], bins=bins_psi, density=True)
            plot["Ppsic_long"], _ = np.histogram(psic[~short], bins=bins_psi, density=True)
            plot["mix"] = np.array([mix["mu1"].value, mix["sd1"].value, mix["mu2"].value, mix["sd2"].value, mix["w1"].value])
            plot["long"] = np.array([lm.value, ls.value])
            rng = np.random.default_rng(seeds.analysis_seed("fig9.scatter"))
            pick = rng.choice(len(tau), size=min(len(tau), 8000), replace=False) if len(tau) else np.zeros(0, int)
            plot["scatter_tau"], plot["scatter_psi_ci"] = tau[pick], np.abs(a["stay_psi_ci"][pick])
    plot["split"] = np.array(split)
    return metrics, plot


def draw(d, m):
    plt = plotting.pyplot()
    P = paper.value
    gauss = plotting.gauss
    fig, axs = plt.subplots(2, 2, figsize=(8.5, 6.5))
    bp = d["bins_psi"]
    xc = 0.5 * (bp[1:] + bp[:-1])
    xs = np.linspace(bp[0], bp[-1], 300)
    ax = axs[0, 0]
    for tag, c, lab in (("Dl0", "k", "$D_l$=0"), ("Dl3.6", "tab:blue", "$D_l$=3.6")):
        mu, sd = d[f"fit_{tag}"][:2]
        ax.step(xc, d[f"Ppsic_{tag}"], where="mid", color=c, label=f"SPR {lab}: {mu:.2f}, sd {sd:.2f}")
        ax.plot(xs, gauss(xs, mu, sd), color=c, ls=":")
    ax.plot(xs, gauss(xs, P("S_psic_mean_dl0"), P("S_psic_sd_dl0")), **plotting.PAPER_STYLE,
            label=f"paper SPR {P('S_psic_mean_dl0'):g}, sd {P('S_psic_sd_dl0'):g} / {P('S_psic_sd_dl36'):g}")
    ax.plot(xs, gauss(xs, P("S_psic_mean_dl36"), P("S_psic_sd_dl36")), color="tab:red", ls="-.", lw=1)
    ax.set(xlabel=r"$\psi_c$ (rad)", ylabel=r"$P(\psi_c)$ (rad$^{-1}$)", title="(b) orientation at the corner")
    ax.set_ylim(0, 1.45 * max(np.nanmax(d["Ppsic_Dl0"]), np.nanmax(d["Ppsic_Dl3.6"]), 1.0))  # room above the curves for the legend
    ax.legend(fontsize=7, loc="upper left")
    ax = axs[0, 1]
    split = float(d["split"])
    for tag, c in (("Dl0", "k"), ("Dl3.6", "tab:blue")):
        b = d[f"bins_tau_{tag}"]
        Pt = d[f"Ptau_{tag}"]
        ok = Pt > 0
        ax.semilogy(0.5 * (b[1:] + b[:-1])[ok], Pt[ok], "o", ms=3, color=c,
                    label=f"SPR {tag}: " + r"$\tau_a$=%.3g, $\tau_b$=%.3g s" % tuple(d[f"fit_{tag}"][2:]))
        # the fitted exponentials, each scaled to the P(tau) mass on its side of the split
        ta, tb = d[f"fit_{tag}"][2:]
        centres = 0.5 * (b[1:] + b[:-1])
        width = b[1] - b[0]
        below, above = centres < split, centres >= split
        for sel, m in ((below, ta), (above, tb)):
            if np.isfinite(m) and m > 0 and sel.any() and Pt[sel].sum() > 0:
                shape = np.exp(-centres[sel] / m)
                ax.semilogy(centres[sel], shape * Pt[sel].sum() * width / (shape.sum() * width), color=c, ls="-", lw=0.8)
    ax.axvline(split, color="0.5", ls=":", lw=1)
    ax.plot([], [], " ", label=rf"paper SPR: $\tau_a$={P('S_tau_a_dl0'):g}, $\tau_b$={P('S_tau_b_dl0'):g} s")
    ax.plot([], [], " ", label=rf"paper experiment: $\tau_a$={P('E_tau_a'):g}, $\tau_b$={P('E_tau_b'):g} s")
    ax.plot([], [], "k-", lw=0.8, label=r"fitted exponentials ($\tau<35$ s, $\tau\geq35$ s)")
    ax.set(xlabel=r"$\tau$ (s)", ylabel=r"$P(\tau)$ (s$^{-1}$)", title="(d) trapping times", xlim=(0, 250))
    lowest = min((d[f"Ptau_{t}"][d[f"Ptau_{t}"] > 0].min() for t in ("Dl0", "Dl3.6") if (d[f"Ptau_{t}"] > 0).any()), default=1e-6)
    ax.set_ylim(lowest / 5, None)  # the data's range: the fitted lines continue below it
    ax.legend(fontsize=7, loc="upper right")  # the decay leaves that corner empty
    ax = axs[1, 0]
    ax.scatter(d["scatter_psi_ci"], d["scatter_tau"], s=2, c="k", alpha=0.3, rasterized=True)
    ax.axhline(split, color="0.5", ls=":", lw=1)
    ax.set(yscale="log", xlabel=r"$|\psi_{ci}|$ (rad)", ylabel=r"$\tau$ (s)", title="(e) trapping time vs entry angle ($D_l$=0)")
    ax = axs[1, 1]
    mu1, sd1, mu2, sd2, w1 = d["mix"]
    ax.step(xc, d["Ppsic_short"], where="mid", color="tab:green", label=rf"$\tau<{split:g}$ s: $\mu$={mu1:.2f}/{mu2:.2f}")
    ax.plot(xs, w1 * gauss(xs, mu1, sd1) + (1 - w1) * gauss(xs, mu2, sd2), color="tab:green", ls=":")
    lm, ls_ = d["long"]
    ax.step(xc, d["Ppsic_long"], where="mid", color="tab:purple", label=rf"$\tau\geq{split:g}$ s: $\mu$={lm:.2f}, sd {ls_:.2f}")
    ax.plot(xs, gauss(xs, lm, ls_), color="tab:purple", ls=":")
    m1, m2, s1 = P("S_short_mu1"), P("S_short_mu2"), P("S_short_sd1")
    ax.plot(xs, 0.5 * gauss(xs, m1, s1) + 0.5 * gauss(xs, m2, s1), **plotting.PAPER_STYLE, label=f"paper short: {m1:g}/{m2:g}, sd {s1:g}")
    ax.plot(xs, gauss(xs, P("S_long_mean"), P("S_long_sd")), color="tab:red", ls="-.", lw=1,
            label=f"paper long: {P('S_long_mean'):g}, sd {P('S_long_sd'):g}")
    ax.set(xlabel=r"$\psi_c$ (rad)", ylabel=r"$P(\psi_c)$ (rad$^{-1}$)", title="(f) split at $\\tau$ = 35 s ($D_l$=0)")
    top = max(np.nanmax(d["Ppsic_short"]), np.nanmax(d["Ppsic_long"]), 1.0)
    ax.set_ylim(0, 1.45 * top)  # room above the curves for the legend
    ax.legend(fontsize=7, loc="upper left", ncol=1)
    fig.suptitle("Fig. 9 replica: 40 mm square, Pe = 13")
    return fig
