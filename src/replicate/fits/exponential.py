"""Exponential fits of the trapping times P(tau), Fig. 9(c,d): maximum likelihood on a truncated
range, its lattice version for times counted in whole samples, and the log-linear fit (replicate.fits)."""
from __future__ import annotations

import math

import numpy as np

from .estimators import NAN, Estimate, finite_1d, grid_edges, nan_estimate, wald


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
    t = finite_1d(tau)
    x = t[(t >= lo) & (t < hi)] - lo
    n = x.size
    window = f"[{lo:g}, {hi:g})"
    if n == 0:
        return nan_estimate(0, unit, f"ML truncated exponential on {window}: no samples")
    xbar = float(np.mean(x))
    if math.isinf(hi):
        if xbar <= 0:
            return nan_estimate(n, unit, f"ML exponential on {window}: all samples at lo")
        return wald(xbar, xbar / math.sqrt(n), n, unit,
                    f"ML exponential on {window}: m = mean(tau - lo); se = m/sqrt(n); Wald 95% CI")
    L = hi - lo
    if xbar >= 0.5 * L:
        return Estimate(math.inf, NAN, NAN, math.inf, n, unit,
                        f"ML truncated exponential on {window} diverged: "
                        f"mean(tau-lo)={xbar:.4g} >= (hi-lo)/2={0.5 * L:.4g}, likelihood maximal as m -> inf")
    if xbar <= 0:
        return nan_estimate(n, unit, f"ML truncated exponential on {window}: all samples at lo")

    def g(m):
        return _trunc_exp_mean(m, L) - xbar

    a = xbar  # truncated mean < m for every finite m, so g(xbar) < 0
    b = max(2.0 * xbar, L)
    while g(b) <= 0.0:  # g -> L/2 - xbar > 0 as m -> inf, so this terminates
        b *= 2.0
        if b > 1e300:
            return Estimate(math.inf, NAN, NAN, math.inf, n, unit,
                            f"ML truncated exponential on {window}: root not bracketed "
                            f"(mean(tau-lo) numerically at (hi-lo)/2)")
    if g(a) >= 0.0:  # only possible through rounding when L/xbar is huge
        m = xbar
    else:
        m = optimize.brentq(g, a, b, xtol=1e-12 * max(xbar, 1e-300), rtol=4 * np.finfo(float).eps)
    var = _trunc_exp_var(m, L)
    se = m * m / math.sqrt(n * var) if var > 0 else NAN
    return wald(m, se, n, unit,
                f"ML truncated exponential on {window} (brentq on score); se from Fisher information; Wald 95% CI")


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
    t = finite_1d(tau)
    n_all = np.rint(t / step)
    if t.size and np.max(np.abs(t - n_all * step)) > 1e-6 * step + 1e-9 * np.max(np.abs(t)):
        raise ValueError(f"tau: not on the lattice of step {step:g} s (a duration is a whole number of samples)")
    n_lo = max(1, math.ceil(lo / step - 1e-9))
    n_hi = math.ceil(hi / step - 1e-9) if math.isfinite(hi) else math.inf  # tau < hi  <=>  N < hi / step
    N = n_all[(n_all >= n_lo) & (n_all < n_hi)]
    n = N.size
    window = f"[{lo:g}, {hi:g}), lattice {step:g} s"
    if n == 0:
        return nan_estimate(0, unit, f"ML geometric (lattice) on {window}: no samples")
    k = N - n_lo
    kbar = float(np.mean(k))
    K = n_hi - n_lo
    if kbar <= 0:
        return nan_estimate(n, unit, f"ML geometric (lattice) on {window}: all stays at the first lattice point")
    if math.isinf(K):
        q = kbar / (1.0 + kbar)
    else:
        if kbar >= 0.5 * (K - 1):
            return Estimate(
                math.inf,
                NAN,
                NAN,
                math.inf,
                n,
                unit,
                f"ML truncated geometric (lattice) on {window} diverged: "
                f"mean k = {kbar:.4g} >= (K-1)/2 = {0.5 * (K - 1):.4g}",
            )
        q = optimize.brentq(
            lambda qq: _trunc_geom_mean(qq, K) - kbar, 1e-12, 1.0 - 1e-12, xtol=1e-15, rtol=4 * np.finfo(float).eps
        )
    theta = math.log(q)
    m = -step / theta
    var = _trunc_geom_var(q, K)
    se = (step / theta ** 2) / math.sqrt(n * var) if var > 0 else NAN
    return wald(
        m,
        se,
        n,
        unit,
        f"ML {'truncated ' if math.isfinite(K) else ''}geometric on the sampling lattice {window}: "
        f"m = -step/log q; se from Fisher information; Wald 95% CI",
    )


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
    t = finite_1d(tau)
    t = t[(t >= lo) & (t < hi)]
    window = f"[{lo:g}, {hi:g})"
    if t.size == 0:
        return nan_estimate(0, unit, f"log-linear histogram fit on {window}: no samples")
    if math.isinf(hi):
        top = float(t.max())
        k = int(math.floor((top - lo) / bw)) + 1
        edges = lo + bw * np.arange(k + 1)
    else:
        edges = grid_edges(lo, hi, bw, include_hi=False)
        t = t[t < edges[-1]]
    counts, _ = np.histogram(t, bins=edges)
    n = int(counts.sum())
    centres = 0.5 * (edges[:-1] + edges[1:])
    nz = counts >= max(int(min_count), 1)
    if contiguous and not nz.all():
        nz[int(np.argmin(nz)):] = False
    if nz.sum() < 2:
        return nan_estimate(n, unit, f"log-linear histogram fit on {window}: fewer than 2 usable bins")
    coef, cov = np.polyfit(centres[nz], np.log(counts[nz]), 1, w=np.sqrt(counts[nz]), cov="unscaled")
    slope, se_slope = float(coef[0]), float(math.sqrt(cov[0, 0]))
    base = (f"WLS line to log(count) vs bin centre on {window}, bin width {bw:g}, "
            f"weights sqrt(count), {int(nz.sum())} bins with count >= {max(int(min_count), 1)}"
            + (" (leading run)" if contiguous else ""))
    if slope >= 0:
        return Estimate(math.inf, NAN, NAN, math.inf, n, unit,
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

