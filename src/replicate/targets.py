"""One measurement per paper figure: analyses -> metrics (with uncertainties) and plot data.

``measure(target, params, analyses, frames)`` dispatches to ``fig2d`` ... ``fig9``.
Each returns ``(metrics, plotdata)``: ``metrics["metrics"]`` maps a metric name to
``{"value", "ci_low", "ci_high", "se", "n", "unit", "method", "description"}`` and
``plotdata`` is a dict of arrays that :mod:`replicate.plotting` draws, so that a
plot-only change never re-runs a fit.  The paper's own numbers are listed under
``metrics["paper"]`` for the figure to draw in; the scorecard compares them.

Uncertainties (REPLICATION.md: every number with its error bar and n):
* means over independent stays (tau): scipy.stats.bootstrap over stays;
* statistics of correlated samples (psi_c inside a stay, psi_b along a
  trajectory, velocities): the spread of the per-shard values, se = sd/sqrt(k)
  with a Student-t interval (k independent shards), or a cluster bootstrap over
  stays for psi_c;
* fits: the fit's own standard error (fits.py) where samples are independent.
"""
from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import numpy as np
from scipy import stats

from . import dynamics, fits, geometry, kinematics
from .config import git_commit
from .fits import Estimate

CI_T = 0.975


# ---------------------------------------------------------------------- helpers
def metric(est: Estimate, description: str) -> dict:
    m = est.as_metric()
    for k in ("value", "ci_low", "ci_high", "se"):
        if m[k] is not None and not math.isfinite(m[k]):
            m["method"] += f"; {k} = {m[k]} written as null"
            m[k] = None
    m["description"] = description
    return m


def exact(value: float, unit: str, method: str) -> Estimate:
    """A number with no statistical error (analytic)."""
    return Estimate(float(value), 0.0, float(value), float(value), 1, unit, method)


def not_comparable(unit: str, why: str) -> Estimate:
    return Estimate(math.nan, math.nan, math.nan, math.nan, 0, unit, f"not comparable: {why}")


def across_shards(values, unit: str, method: str, pooled: float | None = None) -> Estimate:
    """Mean of per-shard values (or a pooled value) with se = sd/sqrt(k) and a Student-t 95 % CI."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    k = len(v)
    if k == 0:
        return Estimate(math.nan, math.nan, math.nan, math.nan, 0, unit, method + "; no shard has data")
    val = float(v.mean()) if pooled is None else float(pooled)
    if k < 2:
        return Estimate(val, math.nan, math.nan, math.nan, k, unit, method + "; one shard: no error estimate")
    se = float(v.std(ddof=1) / math.sqrt(k))
    q = float(stats.t.ppf(CI_T, k - 1))
    return Estimate(val, se, val - q * se, val + q * se, k, unit, method + f"; se = sd of {k} shard values / sqrt({k}), t CI")


def per_shard(fn, shard: np.ndarray, n_shards: int, *arrays):
    return np.array([fn(*[a[shard == i] for a in arrays]) if np.any(shard == i) else np.nan for i in range(n_shards)])


def cluster_bootstrap(values, clusters, stat: str, unit: str, method: str, seed: int, B: int = 400) -> Estimate:
    """Mean or sd (ddof=1) of pooled samples; CI by resampling whole clusters with replacement.

    Samples within a cluster (a block of consecutive stays, see :func:`stay_blocks`)
    are correlated, clusters nearly independent: each replicate draws the clusters
    with replacement (multinomial weights on per-cluster sums), so the interval
    reflects the number of clusters, not the number of samples.
    """
    values = np.asarray(values, float)
    clusters = np.asarray(clusters)
    ok = np.isfinite(values)
    values, clusters = values[ok], clusters[ok]
    if len(values) < 3 or stat not in ("mean", "sd"):
        return Estimate(math.nan, math.nan, math.nan, math.nan, len(values), unit, method + "; too few samples")
    _, inv = np.unique(clusters, return_inverse=True)
    K = inv.max() + 1
    cnt = np.bincount(inv, minlength=K).astype(float)
    s1 = np.bincount(inv, values, minlength=K)
    s2 = np.bincount(inv, values * values, minlength=K)
    rng = np.random.default_rng(seed)
    w = rng.multinomial(K, np.full(K, 1.0 / K), size=B).astype(float)  # (B, K) stay multiplicities

    def _stat(n, a, b):
        mean = a / n
        return mean if stat == "mean" else np.sqrt(np.maximum(b - n * mean**2, 0) / (n - 1))

    reps = _stat(w @ cnt, w @ s1, w @ s2)
    val = float(_stat(cnt.sum(), s1.sum(), s2.sum()))
    lo, hi = np.percentile(reps, [2.5, 97.5])
    return Estimate(val, float(reps.std(ddof=1)), float(lo), float(hi), len(values), unit,
                    method + f"; cluster bootstrap over {K} blocks, {B} resamples, percentile CI; n = samples")


def stay_blocks(a: dict, block_s: float) -> np.ndarray:
    """Block label of every stay: (shard, start time // block_s).

    Consecutive stays are correlated through the direction in which the rod goes
    round the chamber (measured at Pe = 13: correlation of the arrival side 0.73 at
    lag 1, 0.09 at lag 10, 0.02 at lag 20 stays, ~25 s per stay), so psi_c samples
    are resampled in blocks much longer than that; tau itself is not (lag-1
    correlation of log tau -0.02), so stays are resampled singly for <tau>.
    """
    return a["stay_shard"].astype(np.int64) * 10**9 + np.floor(a["stay_t0"] / block_s).astype(np.int64)


def _seeds(analyses: dict) -> list:
    out = []
    for name, a in analyses.items():
        for m in json.loads(str(a["shard_meta"])):
            out.append({"experiment": name, "shard": m["shard"], "entropy": m["seed_entropy"], "spawn_key": m["seed_spawn_key"]})
    return out


def _counters(analyses: dict) -> dict:
    out = {}
    for name, a in analyses.items():
        tot = {}
        for m in json.loads(str(a["shard_meta"])):
            for k, v in m["counters"].items():
                tot[k] = tot.get(k, 0) + v
        out[name] = tot
    return out


def params_hash(params: dict) -> str:
    return hashlib.sha256(json.dumps(params, sort_keys=True, default=str).encode()).hexdigest()[:12]


def _n_shards(a: dict) -> int:
    return len(a["n_frames"])


def envelope_offset(psi_b, s, side, l_r):
    """For boundary samples: (distance travelled from the corner behind, Eq. psib bound - |psi_b|).

    CCW samples (psi_b >= 0) have travelled s' = mod(s, l) from the corner behind them,
    CW samples l - mod(s, l) (the pi-rotation symmetry of Fig. 3(b)).  The kinematic
    curve is Eq. (psib) with psi_b(0) = 0.01 rad from s' = 0, as the paper draws it.
    """
    sm = np.mod(s, side)
    sp = np.where(psi_b >= 0, sm, side - sm)
    return sp, kinematics.psi_b_of_s(sp, 0.01, l_r) - np.abs(psi_b)


# ---------------------------------------------------------------------- targets
def fig3b(p, A, frames):
    a = A["square_pe13"]
    l_r = p["model"]["l_r_mm"]
    side = float(a["side_mm"])
    k = _n_shards(a)
    bnd = a["contact_region"] != geometry.REGION_CORNER
    psi, s, sh = a["contact_psi_b"], a["contact_s"], a["contact_shard"]
    _, off = envelope_offset(psi, s, side, l_r)
    inside = (off >= 0).astype(float)
    frac = per_shard(np.mean, sh[bnd], k, inside[bnd])
    rng = np.random.default_rng(0)
    pick = rng.choice(len(psi), size=min(len(psi), 40000), replace=False) if len(psi) else np.zeros(0, int)
    s_curve = np.linspace(0, side, 400)
    metrics = {
        "fraction_below_kinematic_curve": metric(
            across_shards(frac, "", "fraction of boundary-region contact samples with |psi_b| <= Eq. (psib) (psi_b(0)=0.01 rad) at their distance from the corner behind", float(inside[bnd].mean()) if bnd.any() else None),
            "share of boundary samples the Eq. (psib) curves bound (paper: the curves bound the scatter)",
        ),
        "n_contact_samples": metric(exact(len(psi), "", "count"), "head-in-contact samples (incl. corners)"),
    }
    plot = {"s": s[pick], "psi_b": psi[pick], "region": a["contact_region"][pick], "side": np.array(side), "s_curve": s_curve,
            "psi_curve": kinematics.psi_b_of_s(s_curve, 0.01, l_r)}
    return metrics, plot


def fig3cd(p, A, frames):
    a = A["square_pe13"]
    v_r = p["experiments"]["square_pe13"]["model"]["v_r"]
    x, vh, vc, sh = a["pair_sin_psi_b"], a["pair_v_h"], a["pair_v_c"], a["pair_shard"]
    k = _n_shards(a)
    slope = lambda xx, yy: fits.linear_through_origin(xx, yy, "mm/s").value  # noqa: E731
    vh_fit = fits.linear_through_origin(x, vh, "mm/s")
    vc_fit = fits.linear_through_origin(x**3, vc, "mm/s")
    lin = fits.linear_fit(x, vh, "mm/s")
    bins = np.linspace(-1, 1, 21)
    idx = np.clip(np.digitize(x, bins) - 1, 0, 19)
    cnt = np.bincount(idx, minlength=20)

    def binned(y):
        m = np.bincount(idx, y, 20) / np.maximum(cnt, 1)
        sd = np.sqrt(np.maximum(np.bincount(idx, y * y, 20) / np.maximum(cnt, 1) - m**2, 0))
        return np.where(cnt > 1, m, np.nan), np.where(cnt > 1, sd / np.sqrt(np.maximum(cnt, 1)), np.nan)

    mh, eh = binned(vh)
    mc, ec = binned(vc)
    metrics = {
        "v_h_fit": metric(across_shards(per_shard(slope, sh, k, x, vh), "mm/s", "least squares v_h_par = v_h sin psi_b through the origin (Eq. linear_eqn)", vh_fit.value),
                          "head speed from the fit of Eq. (linear_eqn); the model's v_r = %.2f mm/s" % v_r),
        "v_c_fit": metric(across_shards(per_shard(slope, sh, k, x**3, vc), "mm/s", "least squares v_c_par = a sin^3 psi_b through the origin (Eq. v_c)", vc_fit.value),
                          "prefactor a of v_c_par = a sin^3 psi_b; Eq. (v_c) says a = v_r"),
        "v_h_linear_slope": metric(lin["slope"], "slope of an unconstrained straight line v_h_par vs sin psi_b (samples correlated: se optimistic)"),
        "v_h_linear_intercept": metric(lin["intercept"], "intercept of that line (mm/s)"),
    }
    rng = np.random.default_rng(1)
    pick = rng.choice(len(x), size=min(len(x), 20000), replace=False) if len(x) else np.zeros(0, int)
    plot = {"x": x[pick], "vh": vh[pick], "vc": vc[pick], "bin_centre": 0.5 * (bins[1:] + bins[:-1]), "vh_mean": mh, "vh_se": eh,
            "vc_mean": mc, "vc_se": ec, "v_r": np.array(v_r), "vh_fit": np.array(vh_fit.value), "vc_fit": np.array(vc_fit.value)}
    return metrics, plot


def fig4d(p, A, frames):
    t_cfg = p["target_config"]
    R, l_r, v_r = t_cfg["R_mm"], p["model"]["l_r_mm"], p["model"]["v_r_mm_s"]
    psi_o = float(kinematics.stable_angle(R, l_r))
    T = t_cfg["duration_s"]
    t = np.linspace(0, T, 601)
    curves, sims, devs = [], [], []
    dt = p["model"]["dt_s"]
    for frac in t_cfg["psi0_over_psio"]:
        psi0 = frac * psi_o
        curves.append(kinematics.psi_b_circle(t, psi0, v_r, l_r, R))
        th = -np.pi / 2 + psi0  # head at the bottom of the circle
        init = [-0.5 * l_r * np.cos(th), -R - 0.5 * l_r * np.sin(th), th, l_r]
        m = dynamics.RodModel(v_r=v_r, l_r=l_r, D_r=0.0, D_t=0.0, dt=dt, sliding=p["model"]["sliding"])
        tr = dynamics.simulate(geometry.circle(R), m, T, np.random.default_rng(0), record_interval=T / 600, initial=init)
        n = tr.head / np.hypot(*tr.head.T)[:, None]
        tang = np.stack([-n[:, 1], n[:, 0]], -1)
        ps = np.arctan2((tr.axis * tang).sum(-1), (tr.axis * n).sum(-1))
        sims.append(ps)
        devs.append(np.abs(ps - curves[-1]).max())
    metrics = {
        "psi_o": metric(exact(psi_o, "rad", "Eq. (Stable angle) acos(l_r/2R)"), "stable boundary angle in the circle (paper: ~1.19 rad)"),
        "psi_b_final_min": metric(exact(min(c[-1] for c in curves), "rad", f"Eq. (psit) by solve_ivp at t = {T:g} s, smallest over initial conditions"), "every solution converges to psi_o"),
        "max_sim_vs_ode": metric(exact(max(devs), "rad", f"noise-free SPR kernel (dt = {dt:g} s) vs Eq. (psit)"), "kernel against the kinematic model"),
    }
    plot = {"t": t, "curves": np.array(curves), "sims": np.array(sims), "fracs": np.array(t_cfg["psi0_over_psio"]), "psi_o": np.array(psi_o)}
    return metrics, plot


def fig4e(p, A, frames):
    l_r = p["model"]["l_r_mm"]
    Rs, means, lo, hi, sds = [], [], [], [], []
    metrics = {}
    for name in p["experiment_order"]:
        a = A[name]
        R = float(p["experiments"][name]["chamber"]["size_mm"])
        k = _n_shards(a)
        ab = np.abs(a["contact_psi_b"])
        est = across_shards(a["abs_psi_b_contact_mean"], "rad", "mean |psi_b| of head-in-contact samples", float(ab.mean()) if len(ab) else None)
        sd = across_shards(per_shard(np.std, a["contact_shard"], k, ab), "rad", "sd of |psi_b| of head-in-contact samples", float(ab.std()) if len(ab) else None)
        Rs.append(R / l_r)
        means.append(est.value)
        lo.append(est.ci_low)
        hi.append(est.ci_high)
        sds.append(sd.value)
        metrics[f"mean_abs_psi_b_R{R:g}"] = metric(est, f"simulated mean |psi_b| at R/l_r = {R / l_r:.3g}")
        metrics[f"sd_abs_psi_b_R{R:g}"] = metric(sd, f"spread (sd) of |psi_b| at R/l_r = {R / l_r:.3g}")
    ratio = np.linspace(0.5, 5, 300)
    plot = {"ratio": np.array(Rs), "mean": np.array(means), "ci_low": np.array(lo), "ci_high": np.array(hi), "sd": np.array(sds),
            "curve_ratio": ratio, "curve_psi_o": kinematics.stable_angle(ratio * l_r, l_r)}
    return metrics, plot


def fig5(p, A, frames):
    pes, means, lo, hi, ns = [], [], [], [], []
    reps = []
    B = p["analysis"]["bootstrap_resamples"]
    metrics = {}
    for i, name in enumerate(p["experiment_order"]):
        spec = p["experiments"][name]
        tau = A[name]["stay_tau"]
        est = fits.bootstrap_mean(tau, seed=i, unit="s", n_resamples=B)
        pes.append(spec["Pe"])
        means.append(est.value)
        lo.append(est.ci_low)
        hi.append(est.ci_high)
        ns.append(len(tau))
        rng = np.random.default_rng(1000 + i)
        reps.append(np.array([tau[rng.integers(0, len(tau), len(tau))].mean() for _ in range(min(B, 1000))]) if len(tau) else np.full(min(B, 1000), np.nan))
        metrics[f"mean_tau_Pe{spec['Pe']:g}"] = metric(est, f"mean corner trapping time <tau> at Pe = {spec['Pe']:g}")
    reps = np.array(reps).T  # (B, n_pe)
    for level in p["target_config"]["levels_s"]:
        est = fits.level_crossing_estimate(np.array(pes), np.array(means), reps, level, unit="")
        metrics[f"Pe_at_tau{level:g}"] = metric(est, f"Pe at which <tau> first reaches {level:g} s (linear interpolation; CI from bootstrap replicates of every <tau>)")
    plot = {"Pe": np.array(pes), "mean": np.array(means), "ci_low": np.array(lo), "ci_high": np.array(hi), "n": np.array(ns)}
    return metrics, plot


def _trajectory(fr, burn_in, duration):
    """Head, centre and tail of the frames between burn_in and burn_in + duration (s)."""
    t = fr["t"]
    sel = (t >= burn_in) & (t <= burn_in + duration)
    th = fr["theta"][sel]
    e = np.stack([np.cos(th), np.sin(th)], -1)
    c = fr["centre"][sel]
    half = 0.5 * fr["length"][sel][:, None]
    return c + half * e, c, c - half * e


def fig6b(p, A, frames):
    name = p["experiment_order"][0]
    a = A[name]
    burn = p["analysis"]["burn_in_s"]
    head, centre, tail = _trajectory(frames[0], burn, p["target_config"]["duration_s"])
    metrics = {
        "contact_fraction": metric(across_shards(a["contact_fraction"], "", "fraction of samples with the head in contact (analysis.contact_rule)"),
                                   "how much of the time the head follows the circular wall (paper: the rod moves along the boundary)"),
        "mean_abs_psi_b": metric(across_shards(a["abs_psi_b_contact_mean"], "rad", "mean |psi_b| of head-in-contact samples"), "mean boundary angle at R = 20 mm, Pe = 9.5"),
    }
    plot = {"head": head, "centre": centre, "tail": tail, "R": np.array(p["experiments"][name]["chamber"]["size_mm"])}
    return metrics, plot


def fig7(p, A, frames):
    burn = p["analysis"]["burn_in_s"]
    plot, metrics = {}, {}
    pes = []
    for i, name in enumerate(p["experiment_order"]):
        a = A[name]
        pe = p["experiments"][name]["Pe"]
        pes.append(pe)
        head, centre, tail = _trajectory(frames[i], burn, p["target_config"]["duration_s"])
        plot[f"head{i}"], plot[f"centre{i}"], plot[f"tail{i}"] = head, centre, tail
        rc = a["region_counts"]
        frac = rc[:, geometry.REGION_CORNER] / rc.sum(1)
        metrics[f"corner_fraction_Pe{pe:g}"] = metric(across_shards(frac, "", "fraction of samples with the head in a corner region"), f"time share trapped in corners at Pe = {pe:g}")
        metrics[f"mean_tau_Pe{pe:g}"] = metric(fits.bootstrap_mean(a["stay_tau"], seed=i, unit="s", n_resamples=p["analysis"]["bootstrap_resamples"]), f"<tau> at Pe = {pe:g}")
    plot["Pe"] = np.array(pes)
    plot["side"] = np.array(float(A[p["experiment_order"][0]]["side_mm"]))  # trajectories: frames[i], numbers: the long runs
    return metrics, plot


def fig8(p, A, frames):
    l_r = p["model"]["l_r_mm"]
    metrics, plot = {}, {}
    bins_s = None
    means = {}
    for tag, name in (("Dl0", "square_pe13"), ("Dl3.6", "square_pe13_dl")):
        a = A[name]
        side = float(a["side_mm"])
        k = _n_shards(a)
        psi, s, sh = a["contact_psi_b"], a["contact_s"], a["contact_shard"]
        sp, off = envelope_offset(psi, s, side, l_r)
        bnd = a["contact_region"] != geometry.REGION_CORNER
        bins_s = np.linspace(0, side, 41)
        bins_p = np.arange(0, np.pi / 2 + 1e-9, p["analysis"]["psi_bin_rad"])
        H, _, _ = np.histogram2d(np.mod(s, side), np.abs(psi), bins=[bins_s, bins_p], density=True)
        plot[f"H_{tag}"] = H
        plot["bins_p"] = bins_p
        inside = (off >= 0).astype(float)
        metrics[f"fraction_below_curve_{tag}"] = metric(
            across_shards(per_shard(np.mean, sh[bnd], k, inside[bnd]), "", "fraction of boundary-region samples with |psi_b| <= Eq. (psib)", float(inside[bnd].mean())),
            f"share of boundary samples bounded by the kinematic curve ({tag})")
        ab = np.abs(psi[bnd])
        means[tag] = per_shard(np.mean, sh[bnd], k, ab)
        means[tag] = across_shards(means[tag], "rad", "mean |psi_b| of boundary-region samples", float(ab.mean()))
        metrics[f"mean_abs_psi_b_boundary_{tag}"] = metric(means[tag], f"mean boundary angle ({tag})")
    a, b = means["Dl3.6"], means["Dl0"]
    se = math.hypot(a.se, b.se)
    d = fits._wald(a.value - b.value, se, min(a.n, b.n), "rad", "mean |psi_b| (D_l = 3.6) - (D_l = 0); independent runs: se = hypot of the two se")
    metrics["delta_mean_abs_psi_b"] = metric(d, "effect of length fluctuations on boundary alignment (paper: fluctuations increase the body-wall angle, i.e. lower psi_b)")
    plot["bins_s"] = bins_s
    sc = np.linspace(0, bins_s[-1], 300)
    plot["s_curve"], plot["psi_curve"] = sc, kinematics.psi_b_of_s(sc, 0.01, l_r)
    return metrics, plot


def fig9(p, A, frames):
    an = p["analysis"]
    split = an["tau_split_s"]
    metrics, plot = {}, {}
    for tag, name in (("Dl0", "square_pe13"), ("Dl3.6", "square_pe13_dl")):
        a = A[name]
        psic, stay = a["psic_value"], a["psic_stay"]
        tau = a["stay_tau"]
        block = stay_blocks(a, an["block_s"])[stay] if len(stay) else stay  # resampling unit of the psi_c samples
        seed = 7 if tag == "Dl0" else 8
        if an["psi_fit"] == "moments":
            mean = cluster_bootstrap(psic, block, "mean", "rad", f"sample mean of psi_c in corner stays (blocks of {an['block_s']:g} s)", seed)
            sd = cluster_bootstrap(psic, block, "sd", "rad", f"sample sd of psi_c in corner stays (blocks of {an['block_s']:g} s)", seed + 100)
        else:
            g = fits.gaussian_fit_lsq(psic, an["psi_bin_rad"])
            mean, sd = g["mean"], g["sd"]
        metrics[f"psi_c_mean_{tag}"] = metric(mean, f"mean of P(psi_c), Gaussian fit by {an['psi_fit']} ({tag})")
        metrics[f"psi_c_sd_{tag}"] = metric(sd, f"sd of P(psi_c), Gaussian fit by {an['psi_fit']} ({tag})")
        lsq = fits.gaussian_fit_lsq(psic, an["psi_bin_rad"])
        metrics[f"psi_c_mean_lsq_{tag}"] = metric(lsq["mean"], f"mean of P(psi_c), least-squares Gaussian fit to the histogram ({tag}); samples correlated within stays: se optimistic")
        metrics[f"psi_c_sd_lsq_{tag}"] = metric(lsq["sd"], f"sd of P(psi_c), least-squares Gaussian fit ({tag}); se optimistic")
        se_kw = {"bin_width": an["tau_bin_s"]}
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
        if tag == "Dl0":
            short = tau[stay] < split
            mix = fits.normal_mixture(psic[short], 2, seed=3, n_boot=an.get("mixture_bootstrap", 100), clusters=block[short])
            for k2, v in mix.items():
                metrics[f"short_{k2}"] = metric(v, f"two-normal mixture (ML, sklearn) of psi_c in stays with tau < {split:g} s: {k2}; bootstrap over blocks of stays")
            lm = cluster_bootstrap(psic[~short], block[~short], "mean", "rad", "mean psi_c in stays with tau >= split", 11)
            ls = cluster_bootstrap(psic[~short], block[~short], "sd", "rad", "sd of psi_c in stays with tau >= split", 12)
            metrics["long_mean"] = metric(lm, f"mean psi_c of long stays (tau >= {split:g} s)")
            metrics["long_sd"] = metric(ls, f"sd of psi_c of long stays (tau >= {split:g} s)")
            plot["Ppsic_short"], _ = np.histogram(psic[short], bins=bins_psi, density=True)
            plot["Ppsic_long"], _ = np.histogram(psic[~short], bins=bins_psi, density=True)
            plot["mix"] = np.array([mix["mu1"].value, mix["sd1"].value, mix["mu2"].value, mix["sd2"].value, mix["w1"].value])
            plot["long"] = np.array([lm.value, ls.value])
            rng = np.random.default_rng(2)
            pick = rng.choice(len(tau), size=min(len(tau), 8000), replace=False) if len(tau) else np.zeros(0, int)
            plot["scatter_tau"], plot["scatter_psi_ci"] = tau[pick], np.abs(a["stay_psi_ci"][pick])
    plot["split"] = np.array(split)
    return metrics, plot


def fig2d(p, A, frames):
    l_r = p["model"]["l_r_mm"]
    metrics, probs, los, his = {}, [], [], []
    ratios = p["target_config"]["lr_over_l"]
    for ratio, name in zip(ratios, p["experiment_order"]):
        side = l_r / ratio
        if name is None:
            why = f"a rigid rod of l_r = {l_r:g} mm does not fit in a {side:g} mm square (diagonal {side * math.sqrt(2):.3g} mm)"
            for r in ("corner", "boundary", "centre"):
                metrics[f"P_{r}_lr_over_l{ratio:g}"] = metric(not_comparable("", why), f"area-normalised probability of the head in the {r} region, l_r/l = {ratio:g}")
            probs.append([np.nan] * 3)
            los.append([np.nan] * 3)
            his.append([np.nan] * 3)
            continue
        a = A[name]
        areas = a["region_areas"]
        rc = a["region_counts"].astype(float)
        dens = rc / rc.sum(1, keepdims=True) / areas
        pr = dens / dens.sum(1, keepdims=True)  # per shard, area-normalised (Fig. 2(c,d))
        pooled = (rc.sum(0) / rc.sum() / areas) / (rc.sum(0) / rc.sum() / areas).sum()
        row, lo_, hi_ = [], [], []
        for j, r in enumerate(("centre", "boundary", "corner")):
            est = across_shards(pr[:, j], "", f"area-normalised occupancy of the {r} region (fractions / areas, normalised)", float(pooled[j]))
            metrics[f"P_{r}_lr_over_l{ratio:g}"] = metric(est, f"area-normalised probability of the head in the {r} region, l_r/l = {ratio:g}")
            row.append(est.value)
            lo_.append(est.ci_low)
            hi_.append(est.ci_high)
        probs.append(row)
        los.append(lo_)
        his.append(hi_)
    plot = {"ratios": np.array(ratios), "P": np.array(probs), "lo": np.array(los), "hi": np.array(his)}
    return metrics, plot


#: The paper's numbers each figure draws in (value, what); the scorecard (issue 4) holds the claims.
PAPER = {
    "fig3cd": {"v_h": (1.74, "mm/s", "fit of Eq. (linear_eqn) to the worm (experiment)")},
    "fig4d": {"psi_o": (1.19, "rad", "stable angle, Eq. (Stable angle), R = 20 mm, l_r = 15 mm")},
    "fig4e": {"sim_mean": (0.6, "rad", "SPR simulation, R/l_r ~ 1.3 (+- 0.3)"), "exp_mean": (0.8, "rad", "experiment (+- 0.2)")},
    "fig5": {"tau_exp": (37.0, "s", "experimental mean trapping time (+- 8 s)"), "Pe_match": (13.0, "", "Pe at which the paper's <tau_sim> matches")},
    "fig9": {"psi_c_mean_Dl0": (0.78, "rad", "SPR"), "psi_c_sd_Dl0": (0.52, "rad", "SPR"), "psi_c_mean_Dl3.6": (0.78, "rad", "SPR"), "psi_c_sd_Dl3.6": (0.44, "rad", "SPR"),
             "tau_a_Dl0": (15.0, "s", "SPR"), "tau_b_Dl0": (58.0, "s", "SPR"), "tau_a_Dl3.6": (14.0, "s", "SPR"), "tau_b_Dl3.6": (56.0, "s", "SPR"),
             "short_mu1": (0.18, "rad", "SPR"), "short_mu2": (1.39, "rad", "SPR"), "short_sd": (0.23, "rad", "SPR"), "long_mean": (0.79, "rad", "SPR"), "long_sd": (0.45, "rad", "SPR"),
             "exp_psi_c_mean": (0.84, "rad", "experiment"), "exp_psi_c_sd": (0.34, "rad", "experiment"), "exp_tau_a": (16.0, "s", "experiment"), "exp_tau_b": (38.0, "s", "experiment")},
}

MEASURES = {f.__name__: f for f in (fig2d, fig3b, fig3cd, fig4d, fig4e, fig5, fig6b, fig7, fig8, fig9)}


def measure(target: str, params: dict, analyses: dict, frames: list) -> tuple[dict, dict]:
    """Metrics JSON and plot data of ``target`` (see module docstring)."""
    if target not in MEASURES:
        raise ValueError(f"target: got {target!r}, allowed: {sorted(MEASURES)}")
    m, plot = MEASURES[target](params, analyses, frames)
    out = {
        "target": target,
        "config_hash": params_hash(params),
        "git_commit": git_commit(),
        "package": str(Path(__file__).resolve().parent),  # the code that ran (its checkout's commit above)
        "experiments": [e for e in params["experiment_order"] if e],
        "seeds": _seeds(analyses),
        "counters": _counters(analyses),
        "analysis": params["analysis"],
        "paper": {k: {"value": v[0], "unit": v[1], "what": v[2]} for k, v in PAPER.get(target, {}).items()},
        "metrics": m,
    }
    return out, plot
