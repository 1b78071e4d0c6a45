"""Estimates with their uncertainty: the result record, Wald intervals, straight lines, bootstraps,
level crossings, rank correlation and the helpers the figure modules share (replicate.fits)."""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from . import units as _units

#: Largest sample for which bootstrap_mean uses the BCa interval (see there).
BCA_MAX_N = 3000

#: Two-sided 95 % standard-normal quantile used for every Wald interval.
#: scipy.stats.norm.ppf(0.975) as a float (tests/test_fits.py checks it); scipy itself is imported where
#: it is used, so that importing this module (the workflow does, at parse time) stays cheap
Z95 = 1.959963984540054

NAN = float("nan")


def memo(fn):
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
    n_of : what ``n`` counts ("stays (64 rods)", "samples (312 blocks)", "replicates", ...); empty
        where the method says it.
    units : the independent resampling units the interval rests on (rods, or blocks of each rod:
        replicate.fits.units); 0 where the interval is not a resampling over units (an analytic
        number, a model-based fit) or there is none.
    """

    value: float
    se: float
    ci_low: float
    ci_high: float
    n: int
    unit: str
    method: str
    n_of: str = ""
    units: int = 0

    def as_metric(self) -> dict:
        """Plain-python dict for metric files.

        Keys ``value, ci_low, ci_high, se, n, unit, method, n_of, units``; floats are python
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
            "n_of": str(self.n_of),
            "units": int(self.units),
        }


def wald(value: float, se: float, n: int, unit: str, method: str) -> Estimate:
    """Estimate with the symmetric normal-theory interval value +- Z95 * se."""
    value, se = float(value), float(se)
    return Estimate(value, se, value - Z95 * se, value + Z95 * se, int(n), unit, method)


def nan_estimate(n: int, unit: str, method: str) -> Estimate:
    return Estimate(NAN, NAN, NAN, NAN, int(n), unit, method)


def finite_1d(samples) -> np.ndarray:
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


def grid_edges(lo: float, hi: float, width: float, include_hi: bool) -> np.ndarray:
    """Edges lo, lo+w, ... ; the last edge is >= hi if include_hi else <= hi."""
    span = (hi - lo) / width
    k = math.ceil(span - 1e-9) if include_hi else math.floor(span + 1e-9)
    k = max(int(k), 1)
    return lo + width * np.arange(k + 1)



# --------------------------------------------------------------------------- #
# 7, 8. Straight lines -- Eq. (1)
# --------------------------------------------------------------------------- #
def linear_through_origin(x, y, unit: str) -> Estimate:
    """Least-squares slope ``a`` of ``y = a x`` (no intercept).

    ``a = sum(x y) / sum(x^2)`` via :func:`numpy.linalg.lstsq`;
    ``se(a) = sqrt(RSS / (n - 1) / sum(x^2))`` from the residuals; 95 % CI with
    the Student-t quantile on n - 1 degrees of freedom.

    Assumptions: the line passes through the origin; homoscedastic,
    independent errors in y only; x exact.

    Paper: Eq. (1), v_h_par = v_h sin(psi_b); the fit gives
    v_h = 1.74 mm/s.
    """
    from scipy import stats
    x, y = _finite_pairs(x, y)
    n = x.size
    sxx = float(np.dot(x, x))
    if n < 1 or sxx == 0.0:
        return nan_estimate(n, unit, f"LSQ slope through origin: need a nonzero x (n={n})")
    sol, *_ = np.linalg.lstsq(x.reshape(-1, 1), y, rcond=None)
    a = float(sol[0])
    if n < 2:
        return Estimate(a, NAN, NAN, NAN, n, unit, "LSQ slope through origin: n=1, no se")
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
        return {"slope": nan_estimate(n, unit, why), "intercept": nan_estimate(n, unit, why)}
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
@memo
def bootstrap_mean(samples, seed: int, unit: str, n_resamples: int = 2000) -> Estimate:
    """Sample mean with a BCa bootstrap 95 % CI.

    Uses :func:`scipy.stats.bootstrap` with ``method="BCa"`` (bias-corrected and
    accelerated; the percentile interval above ``BCA_MAX_N`` samples), ``n_resamples`` resamples and
    ``rng=numpy.random.default_rng(seed)``;
    ``se`` is the bootstrap ``standard_error``.  If BCa is undefined (e.g. all
    samples equal) the percentile interval is used instead and ``method``
    says so.

    Assumptions: i.i.d. samples (no correlation between samples -- for
    time-correlated data use block averages as the samples).

    Paper: CIs of mean observables such as <tau>(Pe) in Fig. 5.
    """
    from scipy import stats
    x = finite_1d(samples)
    n = x.size
    if n < 2:
        v = float(x[0]) if n == 1 else NAN
        return Estimate(v, NAN, NAN, NAN, n, unit, f"bootstrap mean: need n >= 2 (n={n})")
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
        res = stats.bootstrap(
            (x,),
            np.mean,
            n_resamples=int(n_resamples),
            method="BCa" if n <= BCA_MAX_N else "percentile",
            batch=batch,
            rng=np.random.default_rng(seed),
        )
    lo, hi = float(res.confidence_interval.low), float(res.confidence_interval.high)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        lo, hi = (float(v) for v in np.percentile(res.bootstrap_distribution, [2.5, 97.5]))
        how = "percentile (BCa undefined)"
    return Estimate(value, float(res.standard_error), lo, hi, n, unit,
                    f"sample mean; scipy.stats.bootstrap, {int(n_resamples)} resamples, "
                    f"{how} 95% CI; se = bootstrap standard error", n_of="samples (resampled as independent)")


# --------------------------------------------------------------------------- #
# 10. Level crossing -- Fig. 5
# --------------------------------------------------------------------------- #
def resampled_means(
    x: np.ndarray, n_resamples: int, rng: np.random.Generator, chunk_values: int = 10_000_000
) -> np.ndarray:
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


def level_crossings(x, Y, level: float) -> np.ndarray:
    """:func:`level_crossing` of every row of ``Y`` (B x len(x)) against the same ``x``, +inf where a
    row never reaches ``level`` (or has no finite point): the same arithmetic on the same points, all
    rows at once (a point is dropped where its x or its y is not finite; the rest in x's stable order)."""
    x = np.asarray(x, dtype=float).ravel()
    Y = np.asarray(Y, dtype=float)
    order = np.argsort(np.where(np.isfinite(x), x, np.nan), kind="stable")  # the finite x first, in order
    x, Y = x[order], Y[:, order]
    kept = np.isfinite(Y) & np.isfinite(x)[None, :]
    hit = kept & (Y >= level)
    out = np.full(Y.shape[0], np.inf)
    rows = np.flatnonzero(hit.any(axis=1))
    if rows.size == 0:
        return out
    i = np.argmax(hit[rows], axis=1)  # the first kept point at or above the level
    # the kept point before it (-1: none, the crossing is at or before the first kept point)
    last_kept = np.maximum.accumulate(np.where(kept[rows], np.arange(x.size)[None, :], -1), axis=1)
    prev = np.where(i > 0, last_kept[np.arange(rows.size), np.maximum(i - 1, 0)], -1)
    first = prev < 0
    out[rows[first]] = x[i[first]]
    r, a, b = rows[~first], prev[~first], i[~first]
    x0, x1, y0, y1 = x[a], x[b], Y[r, a], Y[r, b]
    out[r] = x0 + (level - y0) * (x1 - x0) / (y1 - y0)
    return out


def _quantile_inf(c: np.ndarray, q: float) -> float:
    """Linear-interpolation quantile of a sample that may contain +inf."""
    c = np.sort(c)
    h = (c.size - 1) * q
    j, k = int(math.floor(h)), int(math.ceil(h))
    f = h - j
    if math.isinf(c[k]):
        return float(c[j]) if f == 0 else math.inf
    return float(c[j] + (c[k] - c[j]) * f)


def level_crossing_estimate(x, y, y_replicates, level: float, unit: str = "", units: int = 0,
                            kind: str = "rods") -> Estimate:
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

    ``units``: the fewest independent units (``kind``) the replicates of any point were drawn over
    (replicate.fits.units); below 16, no interval.

    Paper: Fig. 5, <tau> reaches 37 +- 8 s at Pe ~ 13.
    """
    xa = np.asarray(x, dtype=float).ravel()
    reps = np.asarray(y_replicates, dtype=float)
    if reps.ndim == 1:
        reps = reps.reshape(1, -1) if reps.size else reps.reshape(0, xa.size)
    if reps.shape[1] != xa.size:
        raise ValueError(f"y_replicates must have shape (B, {xa.size}), got {reps.shape}")
    point = level_crossing(xa, y, level)
    cross = level_crossings(xa, reps, level)  # +inf: a replicate that never crosses
    finite = cross[np.isfinite(cross)]
    n = int(finite.size)
    se = float(np.std(finite, ddof=1)) if n > 1 else NAN
    if cross.size:
        lo, hi = _quantile_inf(cross, 0.025), _quantile_inf(cross, 0.975)
    else:
        lo = hi = NAN
    n_of = f"replicate curves ({units} {kind})" if units else "replicate curves"
    if units and not _units.enough(units):
        se, lo, hi = NAN, NAN, NAN
    if point is None:
        xmax = float(np.nanmax(xa)) if xa.size else NAN
        return Estimate(NAN, se, lo, hi, n, unit, f"not reached up to x={xmax:g}", n_of=n_of, units=units)
    if units and not _units.enough(units):
        return Estimate(float(point), se, lo, hi, n, unit, "first upward crossing of level "
                        f"{level:g} (linear interpolation); " + _units.refusal("the level crossing", units, kind),
                        n_of=n_of, units=units)
    return Estimate(float(point), se, lo, hi, n, unit,
                    f"first upward crossing of level {level:g} (linear interpolation); "
                    f"n = replicate curves that cross; "
                    f"95% CI from percentiles of {cross.size} replicate crossings "
                    f"({cross.size - n} never crossing, counted as +inf)", n_of=n_of, units=units)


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

def covering_edges(lo: float, hi: float, width: float, data=()) -> np.ndarray:
    """Histogram edges ``width`` apart from ``lo`` to at least ``hi``, extended by whole widths below
    and above until every finite value of ``data`` falls in a bin (np.histogram drops what lies
    outside its edges, without a word)."""
    d = np.asarray(data, float)
    d = d[np.isfinite(d)]
    if d.size:
        lo = lo - width * math.ceil(max(0.0, lo - float(d.min())) / width)
        hi = max(hi, float(d.max()))
    n = max(1, math.ceil((hi - lo) / width - 1e-9))
    while lo + n * width < hi:  # rounding: one more bin rather than a value left out
        n += 1
    return lo + width * np.arange(n + 1)


def wilson(k: int, n: int, unit: str, method: str) -> Estimate:
    """The share k/n with its Wilson 95 % interval (scipy.stats.binomtest) and the binomial se
    sqrt(p(1-p)/n); NaN where n = 0.  ``method`` says what the k of n are ("k of n <method>")."""
    if n == 0:
        return Estimate(math.nan, math.nan, math.nan, math.nan, 0, unit, f"not measurable: no {method}")
    from scipy import stats

    ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    p = k / n
    return Estimate(p, math.sqrt(p * (1 - p) / n), float(ci.low), float(ci.high), n, unit, f"{k} of {n} {method}")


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
    n_of = "independent values (one per rod or shard)"
    if k < 2:
        return Estimate(val, math.nan, math.nan, math.nan, k, unit, method + "; one shard: no error estimate",
                        n_of=n_of, units=k)
    if not _units.enough(k):
        return Estimate(val, math.nan, math.nan, math.nan, k, unit, method + "; " + _units.refusal(method, k, "rods"),
                        n_of=n_of, units=k)
    se = float(v.std(ddof=1) / math.sqrt(k))
    q = float(stats.t.ppf(_CI_T, k - 1))
    return Estimate(
        val, se, val - q * se, val + q * se, k, unit, method + f"; se = sd of {k} shard values / sqrt({k}), t CI",
        n_of=n_of, units=k,
    )


def per_shard(fn, shard: np.ndarray, n_shards: int, *arrays):
    return np.array([fn(*[a[shard == i] for a in arrays]) if np.any(shard == i) else np.nan for i in range(n_shards)])

def cluster_bootstrap(values, clusters, stat: str, unit: str, method: str, seed: int, B: int = 400,
                      kind: str = "blocks", k: int | None = None) -> Estimate:
    """Mean or sd (ddof=1) of pooled samples; CI by resampling whole clusters with replacement.

    Samples within a cluster (a rod, or a block of a rod's stays: replicate.fits.units) are
    correlated, clusters independent: each replicate draws the clusters with replacement (multinomial
    weights on per-cluster sums), so the interval reflects the number of clusters, not the number of
    samples.  ``kind`` names the clusters; ``k`` is their number where some hold no sample (clusters
    then 0 .. k-1; None: the distinct labels).  No interval from fewer than 16 clusters.
    """
    values = np.asarray(values, float)
    clusters = np.asarray(clusters)
    ok = np.isfinite(values)
    values, clusters = values[ok], clusters[ok]
    if len(values) < 3 or stat not in ("mean", "sd"):
        return Estimate(math.nan, math.nan, math.nan, math.nan, len(values), unit, method + "; too few samples")
    if k is None:
        _, inv = np.unique(clusters, return_inverse=True)
        K = int(inv.max()) + 1
    else:
        inv, K = clusters.astype(np.int64), int(k)
    n_of = f"correlated samples ({K} independent {kind})"
    if not _units.enough(K):
        mean = float(values.mean())
        val = mean if stat == "mean" else float(values.std(ddof=1))
        return Estimate(val, math.nan, math.nan, math.nan, len(values), unit,
                        method + "; " + _units.refusal(method, K, kind), n_of=n_of, units=K)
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
                    method + f"; cluster bootstrap over {K} {kind}, {B} resamples, percentile CI; n = samples",
                    n_of=n_of, units=K)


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
        out[b] = (wdx @ dy) / den if den > 0 else NAN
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
        return nan_estimate(n, unit, "Spearman rank correlation: fewer than 3 pairs")
    rho = float(stats.spearmanr(x, y).statistic)
    B = int(n_resamples)
    reps = _spearman_of_resamples(x, y, np.random.default_rng(seed).integers(0, n, (B, n)))
    lo, hi = np.percentile(reps, [2.5, 97.5])
    return Estimate(rho, float(np.std(reps, ddof=1)), float(lo), float(hi), n, unit,
                    f"Spearman rank correlation; bootstrap over pairs, {B} resamples, percentile 95% CI")
