"""Gaussian fits of P(psi_c) (Fig. 9(b)) and the normal mixture of its short stays (Fig. 9(f)) (replicate.fits)."""
from __future__ import annotations

import math
import warnings

import numpy as np
from numba import njit

from .. import kernel_cache
from . import units as _units
from .estimators import NAN, Z95, Estimate, finite_1d, grid_edges, memo, nan_estimate, wald


# --------------------------------------------------------------------------- #
# 1, 2. Gaussian fits -- Fig. 9(b)
# --------------------------------------------------------------------------- #
def gaussian_moments(samples, unit: str = "rad") -> dict[str, Estimate]:
    """Mean and standard deviation of ``samples`` by the method of moments.

    Computes the sample mean and the sample sd (``ddof=1``).  Standard errors:
    ``se(mean) = sd / sqrt(n)`` and, by normal theory,
    ``se(sd) = sd / sqrt(2 (n - 1))``.  CIs are Wald, value +- 1.96 se.

    Assumptions: i.i.d. samples; the sd standard error assumes the samples are
    normal (for heavy-tailed data it is too small).  For normal data the
    moments are also the maximum-likelihood Gaussian fit (up to ddof).

    Paper: Fig. 9(b), Gaussian fit of P(psi_c), mean 0.78 rad, sd 0.52 rad.

    Returns ``{"mean": Estimate, "sd": Estimate}``.
    """
    x = finite_1d(samples)
    n = x.size
    if n < 2:
        why = f"sample moments: need n >= 2, got n={n}"
        mean = nan_estimate(n, unit, why) if n == 0 else Estimate(
            float(x[0]), NAN, NAN, NAN, n, unit, why)
        return {"mean": mean, "sd": nan_estimate(n, unit, why)}
    m = float(np.mean(x))
    s = float(np.std(x, ddof=1))
    return {
        "mean": wald(m, s / math.sqrt(n), n, unit,
                     "sample mean; se = sd/sqrt(n); Wald 95% CI"),
        "sd": wald(s, s / math.sqrt(2.0 * (n - 1)), n, unit,
                   "sample sd (ddof=1); se = sd/sqrt(2(n-1)) (normal theory); Wald 95% CI"),
    }


def gaussian_fit_lsq(samples, bin_width: float, range=None, unit: str = "rad") -> dict[str, Estimate]:
    """Least-squares Gaussian fit to the density histogram of ``samples``.

    The histogram has bins of exactly ``bin_width`` starting at ``range[0]``
    (default: ``min(samples)``) and covering ``range[1]`` (default:
    ``max(samples)``); the last bin may extend past ``range[1]``.  Counts are
    converted to a density by dividing by ``N * bin_width`` where ``N`` is the
    number of *all* finite samples, so the histogram estimates the full pdf even
    when ``range`` cuts off tails.  The model is the **unit-area** normal law
    (amplitude fixed to 1, free parameters mean and sd), evaluated as the
    exact bin average ``(Phi(b) - Phi(a)) / bin_width`` rather than the pdf at the
    bin centre, which removes the O(bin_width^2) binning bias of the width.

    Fitted with :func:`scipy.optimize.curve_fit` in two passes: (1) unweighted
    least squares (as a curve drawn over a plotted histogram would be; it gives
    the starting point), then (2) weighted least squares with the Poisson
    standard deviation of each bin predicted by pass 1,
    ``sigma_i = sqrt(max(N P_i, 1)) / (N bin_width)`` (floor of one count so
    that empty tail bins do not dominate), ``absolute_sigma=True``.  Pass 2 is
    reported: the unweighted fit's own covariance (scaled by the pooled
    residual variance) under-states the se by a factor 1.2-1.6 because the
    bin variances are very unequal, while the Poisson-weighted covariance is
    calibrated (Monte Carlo, N = 2000, bin widths 0.1-0.4 sd: z-scores have
    sd 0.95-1.07).  se = sqrt of the diagonal of the covariance returned by
    ``curve_fit``; CI = value +- 1.96 se.  ``n`` is the number of samples inside
    the histogram range.

    Assumptions: the underlying density is (close to) normal; enough bins
    (>= 3 non-trivial) for the covariance to be defined.  Empty bins are kept
    (they carry information on the tails).

    Paper: Fig. 9(b), "Gaussian fit" of P(psi_c) (mean 0.78 rad, sd 0.52 rad).

    Returns ``{"mean": Estimate, "sd": Estimate}``.
    """
    from scipy import optimize, stats

    x = finite_1d(samples)
    n_all = x.size
    if n_all < 2:
        why = f"LSQ Gaussian fit: need >= 2 samples, got {n_all}"
        return {"mean": nan_estimate(n_all, unit, why), "sd": nan_estimate(n_all, unit, why)}
    if not (bin_width > 0):
        raise ValueError(f"bin_width must be > 0, got {bin_width}")
    lo, hi = (float(x.min()), float(x.max())) if range is None else map(float, range)
    edges = grid_edges(lo, hi, float(bin_width), include_hi=True)
    counts, _ = np.histogram(x, bins=edges)
    inside = (x >= edges[0]) & (x <= edges[-1])
    n_in = int(inside.sum())
    dens = counts / (n_all * bin_width)
    a, b = edges[:-1], edges[1:]

    def model(_unused, mu, sd):
        return (stats.norm.cdf(b, mu, sd) - stats.norm.cdf(a, mu, sd)) / bin_width

    method = (f"curve_fit of unit-area normal (bin-averaged) to density histogram, "
              f"bin width {bin_width:g}, Poisson weights from an unweighted first pass; "
              f"se from covariance (absolute sigma); Wald 95% CI")
    if counts.size < 3 or n_in < 2:
        why = f"LSQ Gaussian fit: too few bins ({counts.size}) or samples in range ({n_in})"
        return {"mean": nan_estimate(n_in, unit, why), "sd": nan_estimate(n_in, unit, why)}
    xin = x[inside]
    p0 = (float(np.mean(xin)), max(float(np.std(xin, ddof=1)), 0.5 * bin_width))
    centres = 0.5 * (a + b)
    bounds = ([-np.inf, 1e-12 * bin_width], [np.inf, np.inf])
    try:
        p1, _ = optimize.curve_fit(model, centres, dens, p0=p0, bounds=bounds)
        sigma = np.sqrt(np.maximum(n_all * bin_width * model(None, *p1), 1.0)) / (n_all * bin_width)
        popt, pcov = optimize.curve_fit(model, centres, dens, p0=p1, sigma=sigma,
                                        absolute_sigma=True, bounds=bounds)
    except (RuntimeError, ValueError) as exc:  # no convergence / degenerate histogram
        why = f"LSQ Gaussian fit failed: {exc}"
        return {"mean": nan_estimate(n_in, unit, why), "sd": nan_estimate(n_in, unit, why)}
    se = np.sqrt(np.clip(np.diag(pcov), 0.0, np.inf))
    return {
        "mean": wald(popt[0], se[0], n_in, unit, method),
        "sd": wald(abs(popt[1]), se[1], n_in, unit, method),
    }


# --------------------------------------------------------------------------- #
# 6. Normal mixture -- Fig. 9(f)
# --------------------------------------------------------------------------- #
#: EM settings, sklearn.mixture.GaussianMixture's defaults (the fit below is that algorithm):
#: stop when the mean log-likelihood per sample changes by less than EM_TOL; EM_REG_COVAR is added
#: to every variance (keeps a component from collapsing onto one sample); at most EM_MAX_ITER steps.
EM_TOL = 1e-3
EM_REG_COVAR = 1e-6
EM_MAX_ITER = 100
_EPS10 = 10.0 * float(np.finfo(float).eps)   # sklearn adds this to each component's weight sum
_LOG_2PI = math.log(2.0 * math.pi)


@njit(cache=True)
def em_normal_1d(x, weights, means, variances, tol, max_iter, reg_covar):
    """EM for a 1-D mixture of normals, each with its own variance (arithmetic only).

    The steps of sklearn's GaussianMixture(covariance_type="full") for one feature, in one loop:
    E-step r_ik = w_k N(x_i; mu_k, v_k) / sum_j w_j N(x_i; mu_j, v_j) and the mean
    log-likelihood L; M-step n_k = sum_i r_ik + 10 eps, mu_k = sum_i r_ik x_i / n_k,
    v_k = sum_i r_ik (x_i - mu_k)^2 / n_k + reg_covar, w_k = n_k / sum_j n_j; stop after the
    M-step once |L - L_previous| < tol.  Returns (w, mu, v, iterations, converged, L)."""
    n = x.size
    K = means.size
    w = weights.copy()
    mu = means.copy()
    v = variances.copy()
    resp = np.empty((K, n))
    lp = np.empty(K)
    prec = np.empty(K)
    lnorm = np.empty(K)
    lower = -np.inf
    converged = False
    it = 0
    for it in range(1, max_iter + 1):
        prev = lower
        for k in range(K):
            prec[k] = 1.0 / math.sqrt(v[k])
            lnorm[k] = math.log(prec[k]) + math.log(w[k])
        total = 0.0
        for i in range(n):
            m = -np.inf
            for k in range(K):
                y = (x[i] - mu[k]) * prec[k]
                lp[k] = -0.5 * (_LOG_2PI + y * y) + lnorm[k]
                if lp[k] > m:
                    m = lp[k]
            s = 0.0
            for k in range(K):
                s += math.exp(lp[k] - m)
            lse = m + math.log(s)
            total += lse
            for k in range(K):
                resp[k, i] = math.exp(lp[k] - lse)
        lower = total / n
        wsum = 0.0
        for k in range(K):
            nk = 0.0
            sx = 0.0
            for i in range(n):
                nk += resp[k, i]
                sx += resp[k, i] * x[i]
            nk += _EPS10
            mu[k] = sx / nk
            sv = 0.0
            for i in range(n):
                d = x[i] - mu[k]
                sv += resp[k, i] * d * d
            v[k] = sv / nk + reg_covar
            w[k] = nk
            wsum += nk
        for k in range(K):
            w[k] /= wsum
        if abs(lower - prev) < tol:
            converged = True
            break
    return w, mu, v, it, converged, lower


def _sorted_by_mean(w, mu, v) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    order = np.argsort(mu, kind="stable")
    return mu[order], np.sqrt(v[order]), w[order]


def mixture_ml(x: np.ndarray, K: int, seed: int, n_init: int):
    """Full-data fit: n_init k-means starts (sklearn KMeans, one RandomState(seed) drawn in turn,
    as GaussianMixture(init_params="kmeans", n_init, random_state=seed) does), EM from each, the
    largest likelihood kept.  Equal to GaussianMixture's fit to ~1e-13 (tests/test_fits.py)."""
    from sklearn.cluster import KMeans

    rs = np.random.RandomState(seed)
    X = x.reshape(-1, 1)
    best = None
    for _ in range(int(n_init)):
        lab = KMeans(n_clusters=K, n_init=1, random_state=rs).fit(X).labels_
        nk = np.bincount(lab, minlength=K) + _EPS10
        mu = np.bincount(lab, weights=x, minlength=K) / nk
        v = np.bincount(lab, weights=(x - mu[lab]) ** 2, minlength=K) / nk + EM_REG_COVAR
        fit = kernel_cache.call(em_normal_1d, x, nk / x.size, mu, v, EM_TOL, EM_MAX_ITER, EM_REG_COVAR)
        if best is None or fit[5] > best[5]:
            best = fit
    if not best[4]:
        warnings.warn(f"normal mixture: EM did not converge in {EM_MAX_ITER} iterations (n={x.size})",
                      RuntimeWarning, stacklevel=3)
    return best[0], best[1], best[2]


@memo
def normal_mixture(samples, n_components: int = 2, seed: int = 0, unit: str = "rad",
                   n_boot: int = 100, clusters=None, kind: str = "blocks") -> dict[str, Estimate]:
    """Maximum-likelihood mixture of ``n_components`` normals (1-D).

    Fit by EM, each component its own variance: the algorithm of
    :class:`sklearn.mixture.GaussianMixture` (k-means initialisation, ``n_init=5``,
    ``random_state=seed``, tol 1e-3, reg_covar 1e-6), run in a numba loop
    (:func:`em_normal_1d`, ~6x faster on 630 000 samples; equal to sklearn's fit to ~1e-13,
    tests/test_fits.py).  Components are sorted by mean, so ``mu1 < mu2 < ...``.

    Uncertainty by non-parametric bootstrap: ``n_boot`` (default B = 100)
    resamples of the data with replacement (``numpy`` Generator seeded with
    ``seed``), each refit by EM started from the full-data solution
    (one start; this keeps the refits fast and the component labels aligned)
    and re-sorted by mean.  ``se`` = sd (ddof=1) of the bootstrap replicates;
    CI = value +- 1.96 se; ``value`` = full-data fit; ``n`` =
    number of samples.

    With ``clusters`` (one label per sample, e.g. the corner stay a psi_c sample
    belongs to) the bootstrap resamples whole clusters instead of samples, so
    correlated samples within a cluster do not shrink the error bars.

    Assumptions: components well enough separated that label order by mean is
    stable across resamples; with overlapping components the bootstrap
    distribution can be multimodal and the percentile CI wide.

    Paper: Fig. 9(f), corner orientation in short stays (tau < 35 s) fit by two
    normals, means 0.18 and 1.39 rad, sd 0.23 rad each.

    Returns keys ``mu1..muK``, ``sd1..sdK`` (unit ``unit``) and ``w1..w(K-1)``
    (mixture weights, unit ""; the last weight is 1 - sum of the others).  For
    K = 2: ``mu1, mu2, sd1, sd2, w1``.
    """
    K = int(n_components)
    raw = np.asarray(samples, dtype=float).ravel()
    ok = np.isfinite(raw)
    x = raw[ok]
    n = x.size
    groups = None
    if clusters is not None:
        cl = np.asarray(clusters).ravel()
        if cl.shape != raw.shape:
            raise ValueError(f"clusters: got {cl.size} labels for {raw.size} samples, need one per sample")
        _, inv = np.unique(cl[ok], return_inverse=True)
        order = np.argsort(inv, kind="stable")
        counts = np.bincount(inv)
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        groups = (order, counts, starts)
    keys = ([f"mu{k + 1}" for k in range(K)] + [f"sd{k + 1}" for k in range(K)]
            + [f"w{k + 1}" for k in range(K - 1)])
    units = [unit] * (2 * K) + [""] * (K - 1)
    if n < 2 * K + 1:
        why = f"{K}-component normal mixture: too few samples (n={n})"
        return {k: nan_estimate(n, u, why) for k, u in zip(keys, units)}

    w_full, mu_full, v_full = mixture_ml(x, K, seed, n_init=5)
    mu, sd, w = _sorted_by_mean(w_full, mu_full, v_full)
    point = np.concatenate([mu, sd, w[:-1]])

    rng = np.random.default_rng(seed)
    reps = np.empty((int(n_boot), point.size))
    for b in range(int(n_boot)):
        if groups is None:
            idx = rng.integers(0, n, n)
        else:  # whole clusters with replacement
            order, counts, starts = groups
            pick = rng.integers(0, counts.size, counts.size)
            c = counts[pick]
            ends = np.cumsum(c)
            idx = order[np.arange(ends[-1]) - np.repeat(ends - c, c) + np.repeat(starts[pick], c)]
        bw, bmu, bv = kernel_cache.call(em_normal_1d, x[idx], w, mu, sd ** 2, EM_TOL, EM_MAX_ITER, EM_REG_COVAR)[:3]
        bm, bs, bw = _sorted_by_mean(bw, bmu, bv)
        reps[b] = np.concatenate([bm, bs, bw[:-1]])

    se = reps.std(axis=0, ddof=1) if n_boot > 1 else np.full(point.size, NAN)
    # normal interval from the bootstrap se: the refits start from the full-data solution, so
    # their distribution can sit slightly off the point value and a percentile interval may
    # then exclude it
    lo, hi = point - Z95 * se, point + Z95 * se
    method = (f"{K}-normal mixture by EM (sklearn GaussianMixture's algorithm: k-means init, n_init=5), "
              f"sorted by mean; se from {int(n_boot)} non-parametric bootstrap refits, CI = value +- 1.96 se"
              + (f" resampling {groups[1].size} clusters" if groups is not None else ""))
    k_units = int(groups[1].size) if groups is not None else 0
    n_of = f"correlated samples ({k_units} independent {kind})" if groups is not None else "samples"
    if groups is not None and not _units.enough(k_units):
        method = method.split("; se from")[0] + "; " + _units.refusal(f"the {K}-normal mixture", k_units, kind)
        return {k: Estimate(float(point[i]), NAN, NAN, NAN, n, u, method, n_of=n_of, units=k_units)
                for i, (k, u) in enumerate(zip(keys, units))}
    return {k: Estimate(float(point[i]), float(se[i]), float(lo[i]), float(hi[i]), n, u, method, n_of=n_of,
                        units=k_units)
            for i, (k, u) in enumerate(zip(keys, units))}

