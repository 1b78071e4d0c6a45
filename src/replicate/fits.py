"""Statistical fits used to compare the simulations with Kapadia & Kudrolli.

Library code only: no file I/O, no plotting.  Every fit returns an
:class:`Estimate` (or a ``dict`` of them) holding the point value, its standard
error, a 95 % confidence interval, the sample size actually used, the unit and
a short description of the method, so that figure scripts can write metrics
without re-deriving uncertainties.

Where each function is used in the paper
----------------------------------------
* :func:`gaussian_moments`, :func:`gaussian_fit_lsq` -- Fig. 9(b): Gaussian fits
  of the corner orientation distribution P(psi_c) (mean 0.78 rad, sd 0.52 rad).
* :func:`exp_mean_ml`, :func:`exp_mean_loglinear`, :func:`split_exponential` --
  Fig. 9(c,d): exponential fits of the corner trapping-time distribution
  P(tau) over tau < 35 s and tau >= 35 s (tau_a = 15 s, tau_b = 58 s).
* :func:`normal_mixture` -- Fig. 9(f): the corner orientation psi_c in short stays
  (tau < 35 s) fit by two normals with means 0.18 and 1.39 rad, sd 0.23 rad.
* :func:`linear_through_origin` -- Eq. (linear_eqn): v_h_par = v_h sin(psi_b),
  fit gives v_h = 1.74 mm/s.  :func:`linear_fit` -- general straight-line fits.
* :func:`bootstrap_mean` -- CIs of mean observables (e.g. <tau> in Fig. 5).
* :func:`level_crossing`, :func:`level_crossing_estimate` -- Fig. 5: the mean
  corner trapping time <tau> reaches 37 +- 8 s at Pe ~ 13.

Conventions
-----------
* All confidence intervals are two-sided 95 %.  Wald intervals use
  ``Z95 = scipy.stats.norm.ppf(0.975)`` (1.95996...), except the linear
  regressions, which use Student-t quantiles (say so in ``method``).
* Non-finite input samples (NaN, +-inf) are dropped before fitting; ``n`` counts
  the samples actually used.
* Degenerate inputs (too few samples) never raise: they return NaN fields and a
  ``method`` string that says why.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = [
    "Estimate",
    "Z95",
    "gaussian_moments",
    "gaussian_fit_lsq",
    "exp_mean_ml",
    "exp_mean_loglinear",
    "exp_mean_lattice",
    "split_exponential",
    "normal_mixture",
    "linear_through_origin",
    "linear_fit",
    "bootstrap_mean",
    "level_crossing",
    "level_crossing_estimate",
    "wald",
    "metric",
    "exact",
    "not_comparable",
    "across_shards",
    "per_shard",
    "cluster_bootstrap",
    "spearman",
]

#: Largest sample for which bootstrap_mean uses the BCa interval (see there).
BCA_MAX_N = 3000

#: Two-sided 95 % standard-normal quantile used for every Wald interval.
#: scipy.stats.norm.ppf(0.975) as a float (tests/test_fits.py checks it); scipy itself is imported where
#: it is used, so that importing this module (the workflow does, at parse time) stays cheap
Z95 = 1.959963984540054

_NAN = float("nan")


def _memo(fn):
    """Remember the last results of a pure, costly fit by its arguments (arrays by their bytes).

    The sensitivity study re-measures the same samples under many variants that differ only in
    other fits (tau fit, bin widths): the same mixture and bootstrap come back from here instead of
    being recomputed.  The function must be deterministic in its arguments (a seed among them); its
    results are returned as they are (Estimate is frozen; dicts are copied)."""
    import functools
    import hashlib

    cache: dict = {}

    def key_of(v):
        if isinstance(v, np.ndarray) or (isinstance(v, (list, tuple)) and v and not isinstance(v[0], str)):
            a = np.ascontiguousarray(v)
            return ("array", a.dtype.str, a.shape, hashlib.sha1(a.tobytes()).hexdigest())
        return repr(v)

    @functools.wraps(fn)
    def wrapper(*args, **kw):
        key = (tuple(key_of(a) for a in args), tuple(sorted((k, key_of(v)) for k, v in kw.items())))
        if key not in cache:
            if len(cache) >= 64:
                cache.pop(next(iter(cache)))
            cache[key] = fn(*args, **kw)
        out = cache[key]
        return dict(out) if isinstance(out, dict) else out

    wrapper.cache = cache
    return wrapper


# --------------------------------------------------------------------------- #
# Result container
# --------------------------------------------------------------------------- #
@dataclass(frozen=True)
class Estimate:
    """A point estimate with its uncertainty.

    Attributes
    ----------
    value : point estimate (may be ``nan``; ``inf`` for a divergent ML fit).
    se : standard error of ``value``.
    ci_low, ci_high : bounds of the 95 % confidence interval.
    n : number of samples (or bootstrap replicates, where stated) used.
    unit : physical unit of ``value`` ("rad", "s", "mm/s", "" ...).
    method : one-line human-readable description of how it was obtained.
    """

    value: float
    se: float
    ci_low: float
    ci_high: float
    n: int
    unit: str
    method: str

    def as_metric(self) -> dict:
        """Plain-python dict for metric files.

        Keys ``value, ci_low, ci_high, se, n, unit, method``; floats are python
        ``float``, ``n`` a python ``int``; NaN becomes ``None``.  Infinite values
        are kept as ``float('inf')`` (``json.dumps`` writes them as
        ``Infinity``).
        """

        def _f(v):
            v = float(v)
            return None if math.isnan(v) else v

        return {
            "value": _f(self.value),
            "ci_low": _f(self.ci_low),
            "ci_high": _f(self.ci_high),
            "se": _f(self.se),
            "n": int(self.n),
            "unit": str(self.unit),
            "method": str(self.method),
        }


def wald(value: float, se: float, n: int, unit: str, method: str) -> Estimate:
    """Estimate with the symmetric normal-theory interval value +- Z95 * se."""
    value, se = float(value), float(se)
    return Estimate(value, se, value - Z95 * se, value + Z95 * se, int(n), unit, method)


def _nan_estimate(n: int, unit: str, method: str) -> Estimate:
    return Estimate(_NAN, _NAN, _NAN, _NAN, int(n), unit, method)


def _finite_1d(samples) -> np.ndarray:
    """Flatten to float64 and drop non-finite entries."""
    a = np.asarray(samples, dtype=float).ravel()
    return a[np.isfinite(a)]


def _finite_pairs(x, y) -> tuple[np.ndarray, np.ndarray]:
    """Flatten two equal-length arrays and drop pairs where either is non-finite."""
    x = np.asarray(x, dtype=float).ravel()
    y = np.asarray(y, dtype=float).ravel()
    if x.shape != y.shape:
        raise ValueError(f"x and y must have the same length, got {x.size} and {y.size}")
    keep = np.isfinite(x) & np.isfinite(y)
    return x[keep], y[keep]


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
    x = _finite_1d(samples)
    n = x.size
    if n < 2:
        why = f"sample moments: need n >= 2, got n={n}"
        mean = _nan_estimate(n, unit, why) if n == 0 else Estimate(
            float(x[0]), _NAN, _NAN, _NAN, n, unit, why)
        return {"mean": mean, "sd": _nan_estimate(n, unit, why)}
    m = float(np.mean(x))
    s = float(np.std(x, ddof=1))
    return {
        "mean": wald(m, s / math.sqrt(n), n, unit,
                     "sample mean; se = sd/sqrt(n); Wald 95% CI"),
        "sd": wald(s, s / math.sqrt(2.0 * (n - 1)), n, unit,
                   "sample sd (ddof=1); se = sd/sqrt(2(n-1)) (normal theory); Wald 95% CI"),
    }


def _grid_edges(lo: float, hi: float, width: float, include_hi: bool) -> np.ndarray:
    """Edges lo, lo+w, ... ; the last edge is >= hi if include_hi else <= hi."""
    span = (hi - lo) / width
    k = math.ceil(span - 1e-9) if include_hi else math.floor(span + 1e-9)
    k = max(int(k), 1)
    return lo + width * np.arange(k + 1)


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

    x = _finite_1d(samples)
    n_all = x.size
    if n_all < 2:
        why = f"LSQ Gaussian fit: need >= 2 samples, got {n_all}"
        return {"mean": _nan_estimate(n_all, unit, why), "sd": _nan_estimate(n_all, unit, why)}
    if not (bin_width > 0):
        raise ValueError(f"bin_width must be > 0, got {bin_width}")
    lo, hi = (float(x.min()), float(x.max())) if range is None else map(float, range)
    edges = _grid_edges(lo, hi, float(bin_width), include_hi=True)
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
        return {"mean": _nan_estimate(n_in, unit, why), "sd": _nan_estimate(n_in, unit, why)}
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
        return {"mean": _nan_estimate(n_in, unit, why), "sd": _nan_estimate(n_in, unit, why)}
    se = np.sqrt(np.clip(np.diag(pcov), 0.0, np.inf))
    return {
        "mean": wald(popt[0], se[0], n_in, unit, method),
        "sd": wald(abs(popt[1]), se[1], n_in, unit, method),
    }


# --------------------------------------------------------------------------- #
# 3-5. Exponential trapping-time fits -- Fig. 9(c,d)
# --------------------------------------------------------------------------- #
def _trunc_exp_mean(m: float, L: float) -> float:
    """Mean of the exponential law with scale m truncated to [0, L).

    E[x] = m - L / (exp(L/m) - 1), written with exp(-t) for stability
    (t = L/m); increases from 0 (m -> 0) to L/2 (m -> inf).  For t < 1e-3 the
    series L (1/2 - t/12 + t^3/720) avoids the cancellation near L/2.
    """
    t = L / m
    if t > 700.0:
        return m
    if t < 1e-3:
        return L * (0.5 - t / 12.0 + t ** 3 / 720.0)
    return m - L * math.exp(-t) / (-math.expm1(-t))


def _trunc_exp_var(m: float, L: float) -> float:
    """Variance of the exponential law with scale m truncated to [0, L).

    Var[x] = m^2 - L^2 / (4 sinh^2(L / 2m)) = m^2 (1 - (u / sinh u)^2), u = L/2m;
    a series is used for small u to avoid cancellation.  Limits: m^2 (L -> inf),
    L^2/12 (m -> inf).
    """
    u = 0.5 * L / m
    if u > 350.0:
        return m * m
    if u < 1e-3:
        # 1 - (u/sinh u)^2 = u^2/3 - u^4/15 + O(u^6)
        return m * m * (u * u / 3.0 - u ** 4 / 15.0)
    r = u / math.sinh(u)
    return m * m * (1.0 - r * r)


def exp_mean_ml(tau, lo: float, hi: float, unit: str = "s") -> Estimate:
    """Maximum-likelihood decay constant of an exponential law truncated to [lo, hi).

    Model: p(tau) proportional to exp(-tau/m) on lo <= tau < hi.  Only samples in
    that window are used (``n`` counts them).  With x = tau - lo and
    L = hi - lo the log-likelihood is
    ``l(m) = -n log m - sum(x)/m - n log(1 - exp(-L/m))`` and the score
    equation reduces to ``mean(x) = m - L / (exp(L/m) - 1)``, the truncated
    mean, which increases monotonically from 0 to L/2.  So:

    * ``hi = inf``: closed form ``m = mean(tau - lo)`` (memoryless law).
    * finite ``hi`` and ``mean(x) < L/2``: unique root found with
      :func:`scipy.optimize.brentq`, bracketed between ``mean(x)`` (where the
      truncated mean is below mean(x)) and an upper point grown geometrically
      until it is above.
    * finite ``hi`` and ``mean(x) >= L/2``: the likelihood increases without
      bound as m -> inf (data flat or rising): returns ``value = inf``,
      ``ci = (nan, inf)`` and a ``method`` saying the MLE diverged.  Never raises.

    Standard error from the Fisher information.  In the natural parameter
    theta = -1/m this is an exponential family, so observed and expected
    information agree, ``I(theta) = n Var_m(x)``; by the delta method
    ``se(m) = m^2 / sqrt(n Var_m(x))`` evaluated at the MLE (= m/sqrt(n) when
    hi = inf).  CI = m +- 1.96 se (Wald; it may be poor for small n or when the
    MLE is near divergence).

    Paper: Fig. 9(c,d), exponential fits of P(tau) over tau < 35 s and
    tau >= 35 s giving tau_a = 15 s and tau_b = 58 s.
    """
    from scipy import optimize
    lo = float(lo)
    hi = float(hi)
    if not hi > lo:
        raise ValueError(f"need hi > lo, got lo={lo}, hi={hi}")
    t = _finite_1d(tau)
    x = t[(t >= lo) & (t < hi)] - lo
    n = x.size
    window = f"[{lo:g}, {hi:g})"
    if n == 0:
        return _nan_estimate(0, unit, f"ML truncated exponential on {window}: no samples")
    xbar = float(np.mean(x))
    if math.isinf(hi):
        if xbar <= 0:
            return _nan_estimate(n, unit, f"ML exponential on {window}: all samples at lo")
        return wald(xbar, xbar / math.sqrt(n), n, unit,
                    f"ML exponential on {window}: m = mean(tau - lo); se = m/sqrt(n); Wald 95% CI")
    L = hi - lo
    if xbar >= 0.5 * L:
        return Estimate(math.inf, _NAN, _NAN, math.inf, n, unit,
                        f"ML truncated exponential on {window} diverged: mean(tau-lo)={xbar:.4g} "
                        f">= (hi-lo)/2={0.5 * L:.4g}, likelihood maximal as m -> inf")
    if xbar <= 0:
        return _nan_estimate(n, unit, f"ML truncated exponential on {window}: all samples at lo")

    def g(m):
        return _trunc_exp_mean(m, L) - xbar

    a = xbar  # truncated mean < m for every finite m, so g(xbar) < 0
    b = max(2.0 * xbar, L)
    while g(b) <= 0.0:  # g -> L/2 - xbar > 0 as m -> inf, so this terminates
        b *= 2.0
        if b > 1e300:
            return Estimate(math.inf, _NAN, _NAN, math.inf, n, unit,
                            f"ML truncated exponential on {window}: root not bracketed "
                            f"(mean(tau-lo) numerically at (hi-lo)/2)")
    if g(a) >= 0.0:  # only possible through rounding when L/xbar is huge
        m = xbar
    else:
        m = optimize.brentq(g, a, b, xtol=1e-12 * max(xbar, 1e-300), rtol=4 * np.finfo(float).eps)
    var = _trunc_exp_var(m, L)
    se = m * m / math.sqrt(n * var) if var > 0 else _NAN
    return wald(m, se, n, unit,
                f"ML truncated exponential on {window} (brentq on score); "
                f"se from Fisher information; Wald 95% CI")


def _trunc_geom_mean(q: float, K: float) -> float:
    """Mean of k on {0, ..., K-1} with P(k) proportional to q^k (K may be inf)."""
    if math.isinf(K):
        return q / (1.0 - q)
    return q / (1.0 - q) - K * q ** K / (1.0 - q ** K)


def _trunc_geom_var(q: float, K: float) -> float:
    """Variance of that truncated geometric law."""
    if math.isinf(K):
        return q / (1.0 - q) ** 2
    return q / (1.0 - q) ** 2 - K * K * q ** K / (1.0 - q ** K) ** 2


def exp_mean_lattice(tau, lo: float, hi: float, step: float, unit: str = "s") -> Estimate:
    """ML mean of an exponential duration observed on a sampling lattice, truncated to [lo, hi).

    A stay is measured as tau = N * step, N >= 1 the number of samples inside it (the analysis
    samples every ``step`` s; stays without a sample are never seen).  For an exponential
    duration T of mean m and a sampling phase uniform over [0, step), N = floor(T/step + U) with
    U uniform on [0, 1), so for n >= 1 ``P(N >= n) = q^n (e^{step/m} - 1)/(step/m)`` with
    ``q = exp(-step/m)``, and given N >= 1, N is geometric: ``P(N = n) = (1 - q) q^(n-1)``.  On the
    window lo <= tau < hi, k = N - n_lo (n_lo the first lattice point in the window, at least 1)
    follows the geometric law truncated to k < K, which is an exponential family in log q: its ML
    estimate solves ``mean(k) = E_q[k]`` (closed form q = k/(1+k) when hi = inf; brentq otherwise),
    and m = -step / log q.  se from the Fisher information, n Var_q(k), by the delta method.

    The continuous fit (:func:`exp_mean_ml`) applied to lattice data is biased upwards: a true mean
    of 8 s sampled every 1 s comes back as about 8.6 s (tests/test_fits.py).

    Paper: Fig. 9(c,d), the exponential fits of P(tau) over tau < 35 s and tau >= 35 s.
    """
    from scipy import optimize

    lo, hi, step = float(lo), float(hi), float(step)
    if not hi > lo:
        raise ValueError(f"need hi > lo, got lo={lo}, hi={hi}")
    if not (step > 0 and math.isfinite(step)):
        raise ValueError(f"step: got {step!r}, allowed: a finite sampling interval > 0 s")
    t = _finite_1d(tau)
    n_all = np.rint(t / step)
    if t.size and np.max(np.abs(t - n_all * step)) > 1e-6 * step + 1e-9 * np.max(np.abs(t)):
        raise ValueError(f"tau: not on the lattice of step {step:g} s (a duration is a whole number of samples)")
    n_lo = max(1, math.ceil(lo / step - 1e-9))
    n_hi = math.ceil(hi / step - 1e-9) if math.isfinite(hi) else math.inf  # tau < hi  <=>  N < hi / step
    N = n_all[(n_all >= n_lo) & (n_all < n_hi)]
    n = N.size
    window = f"[{lo:g}, {hi:g}), lattice {step:g} s"
    if n == 0:
        return _nan_estimate(0, unit, f"ML geometric (lattice) on {window}: no samples")
    k = N - n_lo
    kbar = float(np.mean(k))
    K = n_hi - n_lo
    if kbar <= 0:
        return _nan_estimate(n, unit, f"ML geometric (lattice) on {window}: all stays at the first lattice point")
    if math.isinf(K):
        q = kbar / (1.0 + kbar)
    else:
        if kbar >= 0.5 * (K - 1):
            return Estimate(math.inf, _NAN, _NAN, math.inf, n, unit,
                            f"ML truncated geometric (lattice) on {window} diverged: mean k = {kbar:.4g} >= (K-1)/2 = {0.5 * (K - 1):.4g}")
        q = optimize.brentq(lambda qq: _trunc_geom_mean(qq, K) - kbar, 1e-12, 1.0 - 1e-12, xtol=1e-15, rtol=4 * np.finfo(float).eps)
    theta = math.log(q)
    m = -step / theta
    var = _trunc_geom_var(q, K)
    se = (step / theta ** 2) / math.sqrt(n * var) if var > 0 else _NAN
    return wald(m, se, n, unit, f"ML {'truncated ' if math.isfinite(K) else ''}geometric on the sampling lattice {window}: "
                f"m = -step/log q; se from Fisher information; Wald 95% CI")


def exp_mean_loglinear(tau, lo: float, hi: float, bin_width: float, unit: str = "s", *,
                       min_count: int = 1, contiguous: bool = False) -> Estimate:
    """Decay constant from a straight line through log(histogram) -- the semi-log plot method.

    This is the "histogram on a semi-log plot" method the paper appears to use
    for Fig. 9(c,d): bin tau on [lo, hi) with bins of ``bin_width`` starting at
    ``lo`` (only whole bins: for finite ``hi`` samples beyond the last whole bin
    edge <= hi are dropped; for ``hi = inf`` the bins run up to the one holding
    ``max(tau)``), then fit ``log(count) = c + s * centre`` over the non-empty
    bins by weighted least squares with weights ``sqrt(count)`` (Poisson:
    sd(log count) ~ 1/sqrt(count)), via ``np.polyfit(..., w=, cov="unscaled")``,
    so the slope's se follows from the Poisson weights alone.  The decay
    constant is ``m = -1/s`` and ``se(m) = se(s) / s^2`` (delta method);
    CI = m +- 1.96 se.

    Bin selection: bins with ``count >= min_count`` (default 1: the non-empty
    bins); with ``contiguous=True`` only the leading run of such bins, i.e. the
    fit stops at the first bin below ``min_count``.

    Assumptions and caveats: the integral of exp(-tau/m) over a bin is
    proportional to exp(-a/m) for bin start a, so binning itself does not bias
    the slope.  But in a sparse tail the method is biased towards *larger* m:
    isolated counts of 1-2 in bins whose expectation is < 1 are kept while the
    empty bins around them are dropped, and weights from the observed counts
    favour upward fluctuations.  Monte Carlo for an untruncated tail
    (``hi = inf``, m = 58, bin width 5): the default fit is high by about
    +2.8 se (N = 2000) and +1.8 se (N = 20000); ``contiguous=True`` reduces
    this to about +1 se and ``min_count=5, contiguous=True`` to about +0.5 se.
    With well-filled bins (e.g. [0, 35) with m = 15) the bias is negligible.
    The ML fit :func:`exp_mean_ml` has no such bias and is preferable.  A slope
    >= 0 (flat or rising histogram) gives ``value = inf`` and says so in
    ``method``.  ``n`` is the number of samples in the histogram (all bins).

    Paper: Fig. 9(c,d), tau_a = 15 s (tau < 35 s), tau_b = 58 s (tau >= 35 s).
    """
    lo = float(lo)
    hi = float(hi)
    bw = float(bin_width)
    if not hi > lo:
        raise ValueError(f"need hi > lo, got lo={lo}, hi={hi}")
    if not bw > 0:
        raise ValueError(f"bin_width must be > 0, got {bin_width}")
    t = _finite_1d(tau)
    t = t[(t >= lo) & (t < hi)]
    window = f"[{lo:g}, {hi:g})"
    if t.size == 0:
        return _nan_estimate(0, unit, f"log-linear histogram fit on {window}: no samples")
    if math.isinf(hi):
        top = float(t.max())
        k = int(math.floor((top - lo) / bw)) + 1
        edges = lo + bw * np.arange(k + 1)
    else:
        edges = _grid_edges(lo, hi, bw, include_hi=False)
        t = t[t < edges[-1]]
    counts, _ = np.histogram(t, bins=edges)
    n = int(counts.sum())
    centres = 0.5 * (edges[:-1] + edges[1:])
    nz = counts >= max(int(min_count), 1)
    if contiguous and not nz.all():
        nz[int(np.argmin(nz)):] = False
    if nz.sum() < 2:
        return _nan_estimate(n, unit, f"log-linear histogram fit on {window}: fewer than 2 usable bins")
    coef, cov = np.polyfit(centres[nz], np.log(counts[nz]), 1, w=np.sqrt(counts[nz]), cov="unscaled")
    slope, se_slope = float(coef[0]), float(math.sqrt(cov[0, 0]))
    base = (f"WLS line to log(count) vs bin centre on {window}, bin width {bw:g}, "
            f"weights sqrt(count), {int(nz.sum())} bins with count >= {max(int(min_count), 1)}"
            + (" (leading run)" if contiguous else ""))
    if slope >= 0:
        return Estimate(math.inf, _NAN, _NAN, math.inf, n, unit,
                        base + f"; slope {slope:.3g} >= 0: no decay, mean reported as inf")
    m = -1.0 / slope
    return wald(m, se_slope / slope ** 2, n, unit,
                base + "; m = -1/slope, se by delta method; Wald 95% CI")


def split_exponential(tau, split: float = 35.0, method: str = "ml", bin_width: float = 5.0, *,
                      min_count: int = 1, contiguous: bool = False, step: float | None = None) -> dict[str, Estimate]:
    """Two exponential decay constants, below and above ``split``.

    ``tau_a`` is fit on [0, split) and ``tau_b`` on [split, inf), each with
    :func:`exp_mean_lattice` (``method="ml"`` with the sampling interval ``step``: durations that are
    whole numbers of samples), :func:`exp_mean_ml` (``method="ml"`` without ``step``) or :func:`exp_mean_loglinear`
    (``method="loglinear"``, bins of ``bin_width`` starting at 0 and at
    ``split``; ``min_count`` and ``contiguous`` are passed on, see there for the
    tail bias of that method).  ``tau_b`` is the decay constant of the tail, i.e. the
    ML estimate is ``mean(tau - split)`` over tau >= split, not mean(tau).

    Paper: Fig. 9(c,d), P(tau) with tau_a = 15 s (tau < 35 s) and
    tau_b = 58 s (tau >= 35 s).

    Returns ``{"tau_a": Estimate, "tau_b": Estimate}``.
    """
    split = float(split)
    if method == "ml" and step is not None:  # durations on the sampling lattice: the discrete likelihood
        return {"tau_a": exp_mean_lattice(tau, 0.0, split, step), "tau_b": exp_mean_lattice(tau, split, np.inf, step)}
    if method == "ml":
        return {"tau_a": exp_mean_ml(tau, 0.0, split), "tau_b": exp_mean_ml(tau, split, np.inf)}
    if method == "loglinear":
        kw = {"min_count": min_count, "contiguous": contiguous}
        return {"tau_a": exp_mean_loglinear(tau, 0.0, split, bin_width, **kw),
                "tau_b": exp_mean_loglinear(tau, split, np.inf, bin_width, **kw)}
    raise ValueError(f"method must be 'ml' or 'loglinear', got {method!r}")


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
def _em_normal_1d(x, weights, means, variances, tol, max_iter, reg_covar):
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


def _mixture_ml(x: np.ndarray, K: int, seed: int, n_init: int):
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
        fit = _em_normal_1d(x, nk / x.size, mu, v, EM_TOL, EM_MAX_ITER, EM_REG_COVAR)
        if best is None or fit[5] > best[5]:
            best = fit
    if not best[4]:
        warnings.warn(f"normal mixture: EM did not converge in {EM_MAX_ITER} iterations (n={x.size})",
                      RuntimeWarning, stacklevel=3)
    return best[0], best[1], best[2]


@_memo
def normal_mixture(samples, n_components: int = 2, seed: int = 0, unit: str = "rad",
                   n_boot: int = 100, clusters=None) -> dict[str, Estimate]:
    """Maximum-likelihood mixture of ``n_components`` normals (1-D).

    Fit by EM, each component its own variance: the algorithm of
    :class:`sklearn.mixture.GaussianMixture` (k-means initialisation, ``n_init=5``,
    ``random_state=seed``, tol 1e-3, reg_covar 1e-6), run in a numba loop
    (:func:`_em_normal_1d`, ~6x faster on 630 000 samples; equal to sklearn's fit to ~1e-13,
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
        return {k: _nan_estimate(n, u, why) for k, u in zip(keys, units)}

    w_full, mu_full, v_full = _mixture_ml(x, K, seed, n_init=5)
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
        bw, bmu, bv = _em_normal_1d(x[idx], w, mu, sd ** 2, EM_TOL, EM_MAX_ITER, EM_REG_COVAR)[:3]
        bm, bs, bw = _sorted_by_mean(bw, bmu, bv)
        reps[b] = np.concatenate([bm, bs, bw[:-1]])

    se = reps.std(axis=0, ddof=1) if n_boot > 1 else np.full(point.size, _NAN)
    # normal interval from the bootstrap se: the refits start from the full-data solution, so
    # their distribution can sit slightly off the point value and a percentile interval may
    # then exclude it
    lo, hi = point - Z95 * se, point + Z95 * se
    method = (f"{K}-normal mixture by EM (sklearn GaussianMixture's algorithm: k-means init, n_init=5), "
              f"sorted by mean; se from {int(n_boot)} non-parametric bootstrap refits, CI = value +- 1.96 se"
              + (f" resampling {groups[1].size} clusters" if groups is not None else ""))
    return {k: Estimate(float(point[i]), float(se[i]), float(lo[i]), float(hi[i]), n, u, method)
            for i, (k, u) in enumerate(zip(keys, units))}


# --------------------------------------------------------------------------- #
# 7, 8. Straight lines -- Eq. (linear_eqn)
# --------------------------------------------------------------------------- #
def linear_through_origin(x, y, unit: str) -> Estimate:
    """Least-squares slope ``a`` of ``y = a x`` (no intercept).

    ``a = sum(x y) / sum(x^2)`` via :func:`numpy.linalg.lstsq`;
    ``se(a) = sqrt(RSS / (n - 1) / sum(x^2))`` from the residuals; 95 % CI with
    the Student-t quantile on n - 1 degrees of freedom.

    Assumptions: the line passes through the origin; homoscedastic,
    independent errors in y only; x exact.

    Paper: Eq. (linear_eqn), v_h_par = v_h sin(psi_b); the fit gives
    v_h = 1.74 mm/s.
    """
    from scipy import stats
    x, y = _finite_pairs(x, y)
    n = x.size
    sxx = float(np.dot(x, x))
    if n < 1 or sxx == 0.0:
        return _nan_estimate(n, unit, f"LSQ slope through origin: need a nonzero x (n={n})")
    sol, *_ = np.linalg.lstsq(x.reshape(-1, 1), y, rcond=None)
    a = float(sol[0])
    if n < 2:
        return Estimate(a, _NAN, _NAN, _NAN, n, unit, "LSQ slope through origin: n=1, no se")
    rss = float(np.sum((y - a * x) ** 2))
    se = math.sqrt(rss / (n - 1) / sxx)
    q = float(stats.t.ppf(0.975, n - 1))
    return Estimate(a, se, a - q * se, a + q * se, n, unit,
                    "LSQ slope of y = a x (lstsq); se from residuals, n-1 dof; t 95% CI")


def linear_fit(x, y, unit: str) -> dict[str, Estimate]:
    """Ordinary least-squares line ``y = slope x + intercept``.

    Uses :func:`scipy.stats.linregress`; se are its ``stderr`` and
    ``intercept_stderr``; 95 % CIs with the Student-t quantile on n - 2
    degrees of freedom.  ``unit`` is applied to both the slope and the
    intercept (pass the slope unit; the intercept carries the unit of y).

    Assumptions: homoscedastic, independent errors in y only.

    Returns ``{"slope": Estimate, "intercept": Estimate}``.
    """
    from scipy import stats
    x, y = _finite_pairs(x, y)
    n = x.size
    if n < 3 or np.ptp(x) == 0:
        why = f"linregress: need >= 3 points with distinct x (n={n})"
        return {"slope": _nan_estimate(n, unit, why), "intercept": _nan_estimate(n, unit, why)}
    r = stats.linregress(x, y)
    q = float(stats.t.ppf(0.975, n - 2))
    method = "scipy.stats.linregress; se = stderr / intercept_stderr; t 95% CI (n-2 dof)"

    def est(v, s):
        v, s = float(v), float(s)
        return Estimate(v, s, v - q * s, v + q * s, n, unit, method)

    return {"slope": est(r.slope, r.stderr), "intercept": est(r.intercept, r.intercept_stderr)}


# --------------------------------------------------------------------------- #
# 9. Bootstrap mean
# --------------------------------------------------------------------------- #
@_memo
def bootstrap_mean(samples, seed: int, unit: str, n_resamples: int = 2000) -> Estimate:
    """Sample mean with a BCa bootstrap 95 % CI.

    Uses :func:`scipy.stats.bootstrap` with ``method="BCa"`` (bias-corrected and
    accelerated; the percentile interval above ``BCA_MAX_N`` samples), ``n_resamples`` resamples and ``rng=numpy.random.default_rng(seed)``;
    ``se`` is the bootstrap ``standard_error``.  If BCa is undefined (e.g. all
    samples equal) the percentile interval is used instead and ``method``
    says so.

    Assumptions: i.i.d. samples (no correlation between samples -- for
    time-correlated data use block averages as the samples).

    Paper: CIs of mean observables such as <tau>(Pe) in Fig. 5.
    """
    from scipy import stats
    x = _finite_1d(samples)
    n = x.size
    if n < 2:
        v = float(x[0]) if n == 1 else _NAN
        return Estimate(v, _NAN, _NAN, _NAN, n, unit, f"bootstrap mean: need n >= 2 (n={n})")
    value = float(np.mean(x))
    if np.ptp(x) == 0:
        return Estimate(value, 0.0, value, value, n, unit, "bootstrap mean: all samples equal")
    # batch bounds memory for the resamples and for the BCa jackknife (n x (n-1)).
    batch = max(1, min(int(n_resamples), int(2e7 // n)))
    # BCa's acceleration needs an O(n^2) jackknife; beyond BCA_MAX_N samples its skewness
    # correction is O(1/sqrt(n)) and the percentile interval is used instead.
    how = "BCa" if n <= BCA_MAX_N else "percentile (n > %d)" % BCA_MAX_N
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", category=stats.DegenerateDataWarning)
        res = stats.bootstrap((x,), np.mean, n_resamples=int(n_resamples), method="BCa" if n <= BCA_MAX_N else "percentile",
                              batch=batch, rng=np.random.default_rng(seed))
    lo, hi = float(res.confidence_interval.low), float(res.confidence_interval.high)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        lo, hi = (float(v) for v in np.percentile(res.bootstrap_distribution, [2.5, 97.5]))
        how = "percentile (BCa undefined)"
    return Estimate(value, float(res.standard_error), lo, hi, n, unit,
                    f"sample mean; scipy.stats.bootstrap, {int(n_resamples)} resamples, "
                    f"{how} 95% CI; se = bootstrap standard error")


# --------------------------------------------------------------------------- #
# 10. Level crossing -- Fig. 5
# --------------------------------------------------------------------------- #
def resampled_means(x: np.ndarray, n_resamples: int, rng: np.random.Generator, chunk_values: int = 10_000_000) -> np.ndarray:
    """Means of ``n_resamples`` resamples of ``x`` with replacement (NaN where x is empty), drawn in
    blocks of rows: the same numbers as one ``rng.integers(0, n, n)`` per resample (the Generator's
    stream is consumed in the same order; checked in tests/test_fits.py), without a Python loop."""
    n = len(x)
    if n == 0:
        return np.full(n_resamples, np.nan)
    rows = max(1, chunk_values // n)
    out = [x[rng.integers(0, n, (min(rows, n_resamples - k), n))].mean(axis=1) for k in range(0, n_resamples, rows)]
    return np.concatenate(out)


def level_crossing(x, y, level: float) -> float | None:
    """First x at which the piecewise-linear interpolant of y(x) reaches ``level`` from below.

    Points with non-finite x or y are dropped and the rest sorted by x.  Finds
    the first index i with ``y[i] >= level`` and returns the linear
    interpolation between points i-1 and i,
    ``x[i-1] + (level - y[i-1]) (x[i] - x[i-1]) / (y[i] - y[i-1])``.  If the
    first point already satisfies ``y[0] >= level`` returns ``x[0]`` (the
    crossing lies at or before the first sampled x).  Returns ``None`` if y
    never reaches ``level``.

    Paper: Fig. 5, <tau>(Pe) reaches 37 +- 8 s at Pe ~ 13.
    """
    x, y = _finite_pairs(x, y)
    if x.size == 0:
        return None
    order = np.argsort(x, kind="stable")
    x, y = x[order], y[order]
    hit = np.flatnonzero(y >= level)
    if hit.size == 0:
        return None
    i = int(hit[0])
    if i == 0:
        return float(x[0])
    x0, x1, y0, y1 = x[i - 1], x[i], y[i - 1], y[i]
    return float(x0 + (level - y0) * (x1 - x0) / (y1 - y0))


def _quantile_inf(c: np.ndarray, q: float) -> float:
    """Linear-interpolation quantile of a sample that may contain +inf."""
    c = np.sort(c)
    h = (c.size - 1) * q
    j, k = int(math.floor(h)), int(math.ceil(h))
    f = h - j
    if math.isinf(c[k]):
        return float(c[j]) if f == 0 else math.inf
    return float(c[j] + (c[k] - c[j]) * f)


def level_crossing_estimate(x, y, y_replicates, level: float, unit: str = "") -> Estimate:
    """Level crossing of y(x) with a bootstrap-style CI from replicate curves.

    ``value = level_crossing(x, y, level)``.  Each row of ``y_replicates``
    (shape B x len(x), e.g. bootstrap resamples or independent seeds of the
    curve) gives a replicate crossing; replicates that never reach the level
    count as +inf.  ``ci_low, ci_high`` = 2.5 / 97.5 percentiles over all B
    replicates (``ci_high`` is inf when more than ~2.5 % never cross), ``se`` =
    sd (ddof=1) of the finite replicate crossings, ``n`` = number of replicates
    with a crossing.  If y itself never reaches the level, ``value`` is NaN and
    ``method`` is "not reached up to x=<max x>" (the CI still reports the
    replicates).

    Paper: Fig. 5, <tau> reaches 37 +- 8 s at Pe ~ 13.
    """
    xa = np.asarray(x, dtype=float).ravel()
    reps = np.asarray(y_replicates, dtype=float)
    if reps.ndim == 1:
        reps = reps.reshape(1, -1) if reps.size else reps.reshape(0, xa.size)
    if reps.shape[1] != xa.size:
        raise ValueError(f"y_replicates must have shape (B, {xa.size}), got {reps.shape}")
    point = level_crossing(xa, y, level)
    cross = np.array([np.inf if (c := level_crossing(xa, row, level)) is None else c for row in reps],
                     dtype=float)
    finite = cross[np.isfinite(cross)]
    n = int(finite.size)
    se = float(np.std(finite, ddof=1)) if n > 1 else _NAN
    if cross.size:
        lo, hi = _quantile_inf(cross, 0.025), _quantile_inf(cross, 0.975)
    else:
        lo = hi = _NAN
    if point is None:
        xmax = float(np.nanmax(xa)) if xa.size else _NAN
        return Estimate(_NAN, se, lo, hi, n, unit, f"not reached up to x={xmax:g}")
    return Estimate(float(point), se, lo, hi, n, unit,
                    f"first upward crossing of level {level:g} (linear interpolation); "
                    f"95% CI from percentiles of {cross.size} replicate crossings "
                    f"({cross.size - n} never crossing, counted as +inf)")


# ---------------------------------------------------------------------- figure statistics
# Helpers the figure modules share: an Estimate as a metrics-JSON entry, numbers without error,
# the spread over independent rods, and a bootstrap over clusters of correlated samples.
_CI_T = 0.975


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
    from scipy import stats
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    k = len(v)
    if k == 0:
        return Estimate(math.nan, math.nan, math.nan, math.nan, 0, unit, method + "; no shard has data")
    val = float(v.mean()) if pooled is None else float(pooled)
    if k < 2:
        return Estimate(val, math.nan, math.nan, math.nan, k, unit, method + "; one shard: no error estimate")
    se = float(v.std(ddof=1) / math.sqrt(k))
    q = float(stats.t.ppf(_CI_T, k - 1))
    return Estimate(val, se, val - q * se, val + q * se, k, unit, method + f"; se = sd of {k} shard values / sqrt({k}), t CI")

def per_shard(fn, shard: np.ndarray, n_shards: int, *arrays):
    return np.array([fn(*[a[shard == i] for a in arrays]) if np.any(shard == i) else np.nan for i in range(n_shards)])

def cluster_bootstrap(values, clusters, stat: str, unit: str, method: str, seed: int, B: int = 400) -> Estimate:
    """Mean or sd (ddof=1) of pooled samples; CI by resampling whole clusters with replacement.

    Samples within a cluster (a block of consecutive stays, see :func:`replicate.events.stay_blocks`)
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


def _spearman_of_resamples(x: np.ndarray, y: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Spearman's rho of each resample ``(x[idx[b]], y[idx[b]])`` without sorting it again.

    In a resample, element i appears c_i times; every copy of a value shares the average rank of
    its tie group, C_< + (c_group + 1) / 2, where C_< counts the resample's smaller values
    (cumulative counts over the values in sorted order, computed once).  rho is then Pearson's r
    of these ranks weighted by c_i, which is what spearmanr computes on the resample itself
    (tests/test_fits.py checks the two agree), at O(n) per resample instead of O(n log n)."""
    n = x.size
    ux, ix = np.unique(x, return_inverse=True)
    uy, iy = np.unique(y, return_inverse=True)
    out = np.empty(len(idx))
    for b, row in enumerate(idx):
        c = np.bincount(row, minlength=n).astype(float)
        gx = np.bincount(ix, weights=c, minlength=ux.size)
        gy = np.bincount(iy, weights=c, minlength=uy.size)
        rx = (np.cumsum(gx) - gx + (gx + 1.0) / 2.0)[ix]
        ry = (np.cumsum(gy) - gy + (gy + 1.0) / 2.0)[iy]
        w = c / n
        dx, dy = rx - w @ rx, ry - w @ ry
        wdx = w * dx
        den = math.sqrt((wdx @ dx) * ((w * dy) @ dy))
        out[b] = (wdx @ dy) / den if den > 0 else _NAN
    return out


def spearman(x, y, seed: int, unit: str = "", n_resamples: int = 1000) -> Estimate:
    """Spearman rank correlation of paired samples, with a percentile bootstrap CI over the pairs:
    for independent pairs (corner stays).

    The bootstrap is :func:`scipy.stats.bootstrap`'s (paired, percentile, ``rng =
    numpy.random.default_rng(seed)``): the same resamples (``rng.integers(0, n, (B, n))``), the
    same percentile interval and ``se`` = sd (ddof=1) of the replicates; each replicate computed by
    :func:`_spearman_of_resamples` (no re-sort; equal to scipy's to ~1e-15, tests/test_fits.py)."""
    from scipy import stats

    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    n = len(x)
    if n < 3:
        return _nan_estimate(n, unit, "Spearman rank correlation: fewer than 3 pairs")
    rho = float(stats.spearmanr(x, y).statistic)
    B = int(n_resamples)
    reps = _spearman_of_resamples(x, y, np.random.default_rng(seed).integers(0, n, (B, n)))
    lo, hi = np.percentile(reps, [2.5, 97.5])
    return Estimate(rho, float(np.std(reps, ddof=1)), float(lo), float(hi), n, unit,
                    f"Spearman rank correlation; bootstrap over pairs, {B} resamples, percentile 95% CI")
