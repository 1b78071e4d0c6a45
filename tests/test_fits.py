"""Unit tests for replicate.fits on synthetic inputs with known answers.

Tolerances are multiples of the reported standard error (se).  Unless stated
otherwise the check is |estimate - truth| <= K * se with K = 4: for a calibrated
Gaussian estimator the two-sided false-failure probability is 2 * (1 - Phi(4))
= 6.3e-5 per check.  Every test uses a fixed numpy Generator seed, so a pass is
reproducible; the probabilities say how lucky a seed would have to be.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy import optimize

from replicate import fits
from replicate.fits import Estimate

K = 4.0  # 4 se: two-sided false-failure probability 6.3e-5 for a calibrated estimator


def within(est: Estimate, truth: float, k: float = K) -> bool:
    return abs(est.value - truth) <= k * est.se


def ci_contains_value(est: Estimate) -> bool:
    return est.ci_low <= est.value <= est.ci_high


def trunc_exp(rng: np.random.Generator, m: float, L: float, n: int) -> np.ndarray:
    """Exact draws from exp(-x/m) truncated to [0, L) by inverting the CDF."""
    u = rng.random(n)
    return -m * np.log1p(-u * (-np.expm1(-L / m)))


def two_normals(rng, n, mu=(0.18, 1.39), sd=(0.23, 0.23), w1=0.4):
    first = rng.random(n) < w1
    return np.where(first, rng.normal(mu[0], sd[0], n), rng.normal(mu[1], sd[1], n))


# --------------------------------------------------------------------------- #
# Estimate
# --------------------------------------------------------------------------- #
def test_as_metric_plain_types_and_nan_to_none():
    e = Estimate(np.float64(1.5), np.float32(0.25), np.float64(1.0), np.float64(2.0), np.int64(7), "s", "m")
    d = e.as_metric()
    assert set(d) == {"value", "ci_low", "ci_high", "se", "n", "unit", "method", "n_of", "units"}
    assert type(d["value"]) is float and type(d["se"]) is float and type(d["n"]) is int
    assert d == {"value": 1.5, "ci_low": 1.0, "ci_high": 2.0, "se": 0.25, "n": 7, "unit": "s", "method": "m",
                 "n_of": "", "units": 0}
    json.dumps(d)  # plain python objects only
    dn = Estimate(float("nan"), np.nan, np.nan, np.nan, 0, "", "x").as_metric()
    assert dn["value"] is None and dn["se"] is None and dn["ci_low"] is None and dn["ci_high"] is None


def test_estimate_is_frozen():
    e = Estimate(1.0, 0.1, 0.8, 1.2, 3, "", "")
    with pytest.raises(AttributeError):
        e.value = 2.0


# --------------------------------------------------------------------------- #
# Gaussian fits (Fig. 9(b))
# --------------------------------------------------------------------------- #
def test_gaussian_moments_recovers_mean_and_sd():
    rng = np.random.default_rng(101)
    x = rng.normal(0.78, 0.52, 4000)
    r = fits.gaussian_moments(x)
    assert set(r) == {"mean", "sd"}
    assert within(r["mean"], 0.78) and within(r["sd"], 0.52)  # 4 se each: 6e-5
    # the formulas are exactly the documented ones
    assert r["mean"].value == pytest.approx(x.mean(), rel=1e-12)
    assert r["sd"].value == pytest.approx(x.std(ddof=1), rel=1e-12)
    assert r["mean"].se == pytest.approx(x.std(ddof=1) / math.sqrt(4000), rel=1e-12)
    assert r["sd"].se == pytest.approx(x.std(ddof=1) / math.sqrt(2 * 3999), rel=1e-12)
    assert r["mean"].ci_high - r["mean"].value == pytest.approx(1.959964 * r["mean"].se, rel=1e-6)
    assert r["mean"].n == 4000 and r["mean"].unit == "rad"


def test_gaussian_fit_lsq_recovers_mean_and_sd():
    rng = np.random.default_rng(102)
    x = rng.normal(0.78, 0.52, 4000)
    r = fits.gaussian_fit_lsq(x, bin_width=0.1)
    # 4 se: 6e-5; Poisson-weighted LSQ se is calibrated (Monte Carlo z sd 0.9-1.07, see docstring)
    assert within(r["mean"], 0.78) and within(r["sd"], 0.52)
    # the LSQ fit and the moments agree to well within one moments-se
    m = fits.gaussian_moments(x)
    assert abs(r["mean"].value - m["mean"].value) < m["mean"].se
    assert r["mean"].n == 4000


def test_gaussian_fit_lsq_se_matches_normal_theory():
    # Poisson-weighted LSQ on a fine histogram is asymptotically efficient, so its se should equal
    # the normal-theory se of the moments (sd/sqrt(n), sd/sqrt(2(n-1))); measured ratio 1.00-1.03
    # for bin widths 0.05-0.2 rad (0.1-0.4 sd), so +-10 % flags a mis-scaled covariance.
    rng = np.random.default_rng(104)
    x = rng.normal(0.78, 0.52, 4000)
    r, m = fits.gaussian_fit_lsq(x, bin_width=0.1), fits.gaussian_moments(x)
    assert r["mean"].se == pytest.approx(m["mean"].se, rel=0.10)
    assert r["sd"].se == pytest.approx(m["sd"].se, rel=0.10)


def test_gaussian_fit_lsq_with_range_cutting_tails():
    rng = np.random.default_rng(103)
    x = rng.normal(0.78, 0.52, 4000)
    r = fits.gaussian_fit_lsq(x, bin_width=0.1, range=(0.0, 1.6))
    # density normalised by all N, so a truncated histogram still estimates the full law: 4 se, 6e-5
    assert within(r["mean"], 0.78) and within(r["sd"], 0.52)
    assert r["mean"].n == int(np.sum((x >= 0.0) & (x <= 1.6)))


# --------------------------------------------------------------------------- #
# Exponential residence times (Fig. 9(c,d))
# --------------------------------------------------------------------------- #
def test_exp_ml_truncated_head_recovers_15():
    rng = np.random.default_rng(201)
    tau = trunc_exp(rng, 15.0, 35.0, 3000)
    e = fits.exp_mean_ml(tau, 0.0, 35.0)
    assert within(e, 15.0)  # 4 se: 6e-5 (Fisher se; Monte Carlo z sd 0.98)
    assert e.n == 3000 and e.unit == "s" and ci_contains_value(e)


def test_exp_ml_root_is_the_likelihood_maximum():
    rng = np.random.default_rng(202)
    x = trunc_exp(rng, 15.0, 35.0, 500)
    n, L = x.size, 35.0

    def nll(m):
        return n * math.log(m) + x.sum() / m + n * math.log(-math.expm1(-L / m))

    ref = optimize.minimize_scalar(nll, bounds=(1.0, 500.0), method="bounded",
                                   options={"xatol": 1e-10}).x
    e = fits.exp_mean_ml(x, 0.0, L)
    assert e.value == pytest.approx(ref, rel=1e-6)
    # observed information by a numerical second derivative agrees with the analytic se
    h = 1e-3 * ref
    d2 = (nll(ref + h) - 2 * nll(ref) + nll(ref - h)) / h**2
    assert e.se == pytest.approx(1.0 / math.sqrt(d2), rel=1e-3)


def test_exp_ml_tail_closed_form_recovers_58():
    rng = np.random.default_rng(203)
    tau = 35.0 + rng.exponential(58.0, 2000)
    e = fits.exp_mean_ml(tau, 35.0, np.inf)
    assert e.value == pytest.approx(np.mean(tau - 35.0), rel=1e-12)
    assert e.se == pytest.approx(e.value / math.sqrt(2000), rel=1e-12)
    assert within(e, 58.0)  # 4 se: 6e-5


def test_exp_ml_uses_only_the_window():
    rng = np.random.default_rng(204)
    head = trunc_exp(rng, 15.0, 35.0, 800)
    outside = np.concatenate([35.0 + rng.exponential(58.0, 300), [-1.0, np.nan, np.inf]])
    a = fits.exp_mean_ml(head, 0.0, 35.0)
    b = fits.exp_mean_ml(np.concatenate([head, outside]), 0.0, 35.0)
    assert b.value == a.value and b.n == a.n == 800


def test_exp_ml_divergent_returns_inf_without_raising():
    rng = np.random.default_rng(205)
    rising = 35.0 - trunc_exp(rng, 15.0, 35.0, 400)  # density increasing in tau: mean > L/2
    rising = rising[rising < 35.0]
    assert np.mean(rising) >= 17.5
    e = fits.exp_mean_ml(rising, 0.0, 35.0)
    assert e.value == math.inf and "diverged" in e.method
    assert e.as_metric()["value"] == math.inf and e.as_metric()["se"] is None
    # sample mean exactly at the boundary L/2 also diverges
    e2 = fits.exp_mean_ml(np.array([5.0, 30.0, 17.5]), 0.0, 35.0)
    assert e2.value == math.inf
    # just below the boundary the MLE is finite and large: m ~ L^2 / (12 (L/2 - mean))
    d = 1e-6
    e3 = fits.exp_mean_ml(np.array([5.0, 30.0 - 3 * d, 17.5]), 0.0, 35.0)
    assert e3.value == pytest.approx(35.0**2 / (12 * d), rel=1e-3)
    # no samples in the window: NaN, no exception
    assert math.isnan(fits.exp_mean_ml([50.0, 60.0], 0.0, 35.0).value)


def test_exp_loglinear_exact_on_geometric_histogram():
    # counts 1024, 512, ..., 1 in 5-s bins lie exactly on log(count) = c - (ln 2 / 5) t
    counts = 2 ** np.arange(10, -1, -1)
    centres = 2.5 + 5.0 * np.arange(counts.size)
    tau = np.repeat(centres, counts)
    e = fits.exp_mean_loglinear(tau, 0.0, np.inf, 5.0)
    assert e.value == pytest.approx(5.0 / math.log(2.0), rel=1e-10)
    assert e.n == counts.sum()


def test_exp_loglinear_is_sqrt_count_weighted_least_squares():
    # hand-made histogram off a straight line: the fit must be WLS with weights w_i = count_i in
    # the squared residuals (polyfit w = sqrt(count)), slope var = 1 / sum w (x - xbar_w)^2
    counts = np.array([400, 250, 90, 70, 20, 9, 0, 3])
    centres = 2.5 + 5.0 * np.arange(counts.size)
    tau = np.repeat(centres, counts)
    e = fits.exp_mean_loglinear(tau, 0.0, np.inf, 5.0)
    nz = counts > 0
    w, xc, yc = counts[nz].astype(float), centres[nz], np.log(counts[nz])
    xb, yb = np.average(xc, weights=w), np.average(yc, weights=w)
    sxx = np.sum(w * (xc - xb) ** 2)
    slope = np.sum(w * (xc - xb) * (yc - yb)) / sxx
    assert e.value == pytest.approx(-1.0 / slope, rel=1e-10)
    assert e.se == pytest.approx(math.sqrt(1.0 / sxx) / slope**2, rel=1e-10)
    assert e.n == counts.sum()
    # finite hi: only whole bins inside [lo, hi) are used
    e35 = fits.exp_mean_loglinear(tau, 0.0, 33.0, 5.0)  # last whole bin ends at 30
    assert e35.n == counts[:6].sum()


def test_exp_loglinear_head_recovers_15():
    rng = np.random.default_rng(206)
    tau = trunc_exp(rng, 15.0, 35.0, 20000)
    e = fits.exp_mean_loglinear(tau, 0.0, 35.0, 5.0)
    # 4 se: 6e-5; all 7 bins well filled, Monte Carlo bias < 0.1 se and z sd ~1
    assert within(e, 15.0) and ci_contains_value(e)


def test_exp_loglinear_tail_recovers_58_with_filled_bins():
    rng = np.random.default_rng(207)
    tau = 35.0 + rng.exponential(58.0, 20000)
    e = fits.exp_mean_loglinear(tau, 35.0, np.inf, 5.0, min_count=5, contiguous=True)
    # known residual bias ~ +0.5 se (docstring), so 4 se leaves >= 3.5 se: P(fail) < 2.4e-4
    assert within(e, 58.0) and ci_contains_value(e)


def test_exp_loglinear_default_tail_bias_is_as_documented():
    # Default (all non-empty bins) on an untruncated tail is biased high by ~+2.8 se at N = 2000.
    # Mean z over 40 replicates has sd 1/sqrt(40) = 0.16, so [2.0, 3.6] is a +-5 sd window.
    rng = np.random.default_rng(208)
    z = [(lambda e: (e.value - 58.0) / e.se)(
        fits.exp_mean_loglinear(35.0 + rng.exponential(58.0, 2000), 35.0, np.inf, 5.0))
        for _ in range(40)]
    assert 2.0 < np.mean(z) < 3.6


def test_split_exponential_ml_and_loglinear():
    rng = np.random.default_rng(209)
    # each region sampled from its own law, so the truth is known exactly
    tau = np.concatenate([trunc_exp(rng, 15.0, 35.0, 6000), 35.0 + rng.exponential(58.0, 4000)])
    rng.shuffle(tau)
    ml = fits.split_exponential(tau, split=35.0, method="ml")
    assert set(ml) == {"tau_a", "tau_b"}
    assert within(ml["tau_a"], 15.0) and within(ml["tau_b"], 58.0)  # 4 se each: 6e-5
    assert ml["tau_a"].n == 6000 and ml["tau_b"].n == 4000
    ll = fits.split_exponential(tau, method="loglinear", bin_width=5.0, min_count=5, contiguous=True)
    assert within(ll["tau_a"], 15.0)  # 4 se: 6e-5
    assert within(ll["tau_b"], 58.0)  # bias ~ +0.5 se (docstring): P(fail) < 2.4e-4
    with pytest.raises(ValueError):
        fits.split_exponential(tau, method="bogus")


# --------------------------------------------------------------------------- #
# Normal mixture (Fig. 9(f))
# --------------------------------------------------------------------------- #
def test_normal_mixture_recovers_two_components():
    """Its speed (the brief asked < 2 s) is a benchmark's, not a test's: a wall-time bound here failed
    on a slower machine (4.7 s) with nothing wrong (DEVELOPERS.md: speed by benchmark, not a timed test)."""
    rng = np.random.default_rng(301)
    x = two_normals(rng, 5000)
    r = fits.normal_mixture(x, n_components=2, seed=0)
    assert set(r) == {"mu1", "mu2", "sd1", "sd2", "w1"}
    truth = {"mu1": 0.18, "mu2": 1.39, "sd1": 0.23, "sd2": 0.23, "w1": 0.4}
    for k, v in truth.items():
        # 4 bootstrap se: 6e-5 for a normal sampling law; B = 100 makes se uncertain by ~7 %,
        # i.e. effectively >= 3.7 se (P(fail) < 2e-4)
        assert within(r[k], v), (k, r[k], v)
        assert ci_contains_value(r[k]) and r[k].n == 5000
    assert r["w1"].unit == "" and r["mu1"].unit == "rad"


@pytest.mark.parametrize("n, gap, seed", [(3000, 0.4, 7), (40000, 1.2, 3)])
def test_normal_mixture_em_is_sklearns_gaussian_mixture(n, gap, seed):
    """The numba EM is sklearn's algorithm: the full-data fit (k-means starts, n_init=5) and a
    bootstrap refit from given parameters agree with GaussianMixture to 1e-9 (measured ~1e-13)."""
    from sklearn.mixture import GaussianMixture

    rng = np.random.default_rng(311)
    x = np.where(rng.random(n) < 0.4, rng.normal(0.18, 0.23, n), rng.normal(0.18 + gap, 0.3, n))
    gm = GaussianMixture(2, covariance_type="full", n_init=5, random_state=seed).fit(x.reshape(-1, 1))
    w, mu, v = fits.mixture_ml(x, 2, seed, n_init=5)
    np.testing.assert_allclose(np.r_[w, mu, v], np.r_[gm.weights_, gm.means_.ravel(), gm.covariances_.ravel()],
                               rtol=0, atol=1e-9)
    xb = x[rng.integers(0, n, n)]
    ref = GaussianMixture(2, covariance_type="full", n_init=1, weights_init=w, means_init=mu.reshape(-1, 1),
                          precisions_init=(1.0 / v).reshape(-1, 1, 1), random_state=seed).fit(xb.reshape(-1, 1))
    bw, bmu, bv, iters = fits.em_normal_1d(xb, w, mu, v, fits.EM_TOL, fits.EM_MAX_ITER, fits.EM_REG_COVAR)[:4]
    assert iters == ref.n_iter_
    np.testing.assert_allclose(np.r_[bw, bmu, bv], np.r_[ref.weights_, ref.means_.ravel(), ref.covariances_.ravel()],
                               rtol=0, atol=1e-9)


def test_normal_mixture_is_reproducible_for_a_seed():
    rng = np.random.default_rng(302)
    x = two_normals(rng, 1000)
    a = fits.normal_mixture(x, seed=5)
    b = fits.normal_mixture(x, seed=5)
    assert a == b


# --------------------------------------------------------------------------- #
# Linear fits (Eq. (1))
# --------------------------------------------------------------------------- #
def test_linear_through_origin_recovers_slope():
    rng = np.random.default_rng(401)
    psi = rng.uniform(0.0, math.pi / 2, 60)
    x = np.sin(psi)
    y = 1.74 * x + rng.normal(0.0, 0.1, x.size)
    e = fits.linear_through_origin(x, y, unit="mm/s")
    assert e.value == pytest.approx(np.dot(x, y) / np.dot(x, x), rel=1e-12)
    resid = y - e.value * x
    assert e.se == pytest.approx(math.sqrt(resid @ resid / (x.size - 1) / (x @ x)), rel=1e-12)
    assert within(e, 1.74)  # 4 se: t(59) tail ~1.8e-4
    assert ci_contains_value(e) and e.unit == "mm/s" and e.n == 60


def test_linear_through_origin_exact_data():
    x = np.array([0.1, 0.5, 0.9])
    e = fits.linear_through_origin(x, 1.74 * x, unit="mm/s")
    assert e.value == pytest.approx(1.74, rel=1e-14) and e.se == pytest.approx(0.0, abs=1e-12)


def test_linear_fit_recovers_slope_and_intercept():
    rng = np.random.default_rng(402)
    x = np.linspace(0.0, 10.0, 40)
    y = 2.0 * x - 1.0 + rng.normal(0.0, 0.5, x.size)
    r = fits.linear_fit(x, y, unit="")
    assert set(r) == {"slope", "intercept"}
    assert within(r["slope"], 2.0) and within(r["intercept"], -1.0)  # 4 se: t(38) tail ~3e-4
    assert ci_contains_value(r["slope"]) and ci_contains_value(r["intercept"])


# --------------------------------------------------------------------------- #
# Bootstrap mean
# --------------------------------------------------------------------------- #
def test_bootstrap_mean_ci_covers_truth():
    rng = np.random.default_rng(501)
    x = rng.exponential(2.0, 1500)
    e = fits.bootstrap_mean(x, seed=0, unit="s")
    # a 95 % CI misses with probability 5 % a priori; the seed is fixed, so this is deterministic
    assert e.ci_low <= 2.0 <= e.ci_high
    assert within(e, 2.0)  # 4 se: 6e-5
    assert e.value == pytest.approx(x.mean(), rel=1e-12) and ci_contains_value(e)
    # bootstrap se vs sd/sqrt(n): resampling noise 1/sqrt(2*2000) = 1.6 %, so 10 % is > 6 of its sd
    assert e.se == pytest.approx(x.std(ddof=1) / math.sqrt(x.size), rel=0.10)
    assert "BCa" in e.method and e.n == 1500


def test_bootstrap_mean_reproducible_and_degenerate():
    x = np.random.default_rng(502).normal(size=200)
    assert fits.bootstrap_mean(x, seed=3, unit="") == fits.bootstrap_mean(x, seed=3, unit="")
    c = fits.bootstrap_mean(np.full(10, 4.0), seed=0, unit="")
    assert c.value == 4.0 and c.se == 0.0


# --------------------------------------------------------------------------- #
# Level crossing (Fig. 5)
# --------------------------------------------------------------------------- #
def test_level_crossing_exact_interpolation():
    x = np.array([0.0, 1.0, 2.0, 3.0])
    y = np.array([0.0, 10.0, 20.0, 30.0])
    assert fits.level_crossing(x, y, 15.0) == pytest.approx(1.5, abs=1e-15)
    assert fits.level_crossing(x, y, 20.0) == pytest.approx(2.0, abs=1e-15)  # hits a grid point
    assert fits.level_crossing(x, y, 40.0) is None  # unreachable
    assert fits.level_crossing(x, y, -5.0) == 0.0  # already above at the first x
    # first crossing of a non-monotone curve, unsorted input, NaNs dropped
    xs = np.array([3.0, 0.0, 2.0, 1.0, 2.5])
    ys = np.array([30.0, 0.0, 4.0, 12.0, np.nan])
    assert fits.level_crossing(xs, ys, 8.0) == pytest.approx(8.0 / 12.0, abs=1e-15)


def test_level_crossing_estimate_percentiles_and_unreached():
    x = np.arange(0.0, 21.0)  # Pe grid 0..20
    y = 3.0 * x  # crosses 37 at 37/3
    shifts = np.linspace(-6.0, 6.0, 101)
    reps = y[None, :] + shifts[:, None]
    e = fits.level_crossing_estimate(x, y, reps, 37.0, unit="")
    crossings = (37.0 - shifts) / 3.0
    assert e.value == pytest.approx(37.0 / 3.0, abs=1e-12)
    assert e.ci_low == pytest.approx(np.percentile(crossings, 2.5), abs=1e-12)
    assert e.ci_high == pytest.approx(np.percentile(crossings, 97.5), abs=1e-12)
    assert e.se == pytest.approx(np.std(crossings, ddof=1), rel=1e-12)
    assert e.n == 101 and ci_contains_value(e)

    # replicates that never cross count as +inf: with 10 of 20 never crossing, ci_high = inf
    reps2 = np.vstack([y + 1.0] * 10 + [np.zeros_like(y)] * 10)
    e2 = fits.level_crossing_estimate(x, y, reps2, 37.0)
    assert e2.n == 10 and e2.ci_high == math.inf and e2.ci_low == pytest.approx(12.0)

    e3 = fits.level_crossing_estimate(x, y, reps, 100.0)
    assert math.isnan(e3.value) and e3.method == "not reached up to x=20"
    assert e3.as_metric()["value"] is None


# --------------------------------------------------------------------------- #
# Cross-cutting checks
# --------------------------------------------------------------------------- #
def test_every_ci_contains_its_value():
    rng = np.random.default_rng(601)
    g = rng.normal(0.78, 0.52, 1500)
    tau = np.concatenate([trunc_exp(rng, 15.0, 35.0, 1500), 35.0 + rng.exponential(58.0, 800)])
    x = np.linspace(0.05, 1.0, 30)
    y = 1.74 * x + rng.normal(0.0, 0.05, x.size)
    ests = [
        *fits.gaussian_moments(g).values(),
        *fits.gaussian_fit_lsq(g, 0.1).values(),
        fits.exp_mean_ml(tau, 0.0, 35.0),
        fits.exp_mean_ml(tau, 35.0, np.inf),
        fits.exp_mean_loglinear(tau, 0.0, 35.0, 5.0),
        fits.exp_mean_loglinear(tau, 35.0, np.inf, 5.0),
        *fits.split_exponential(tau, method="ml").values(),
        *fits.split_exponential(tau, method="loglinear").values(),
        *fits.normal_mixture(two_normals(rng, 1500), n_boot=30).values(),
        fits.linear_through_origin(x, y, "mm/s"),
        *fits.linear_fit(x, y, "mm/s").values(),
        fits.bootstrap_mean(g, seed=1, unit="rad", n_resamples=500),
    ]
    for e in ests:
        assert isinstance(e, Estimate)
        assert math.isfinite(e.value) and e.se > 0, e
        assert ci_contains_value(e), e
        m = e.as_metric()
        json.dumps(m)


def test_checks_fail_on_purpose_wrong_truth():
    """The tolerance checks above are not vacuous: wrong truths are rejected."""
    rng = np.random.default_rng(701)
    tau = rng.exponential(10.0, 5000)
    ll = fits.exp_mean_loglinear(tau, 0.0, np.inf, 2.0, min_count=5, contiguous=True)
    ml = fits.exp_mean_ml(tau, 0.0, np.inf)
    assert within(ll, 10.0) and within(ml, 10.0)  # 4 se: 6e-5
    assert not within(ll, 20.0) and not within(ml, 20.0)
    assert not within(ml, 11.0)  # 11 is 10 % off; se ~ 10/sqrt(5000) = 0.14, i.e. ~7 se away
    g = fits.gaussian_moments(rng.normal(0.0, 1.0, 2000))
    assert not within(g["mean"], 0.5) and not within(g["sd"], 1.2)
    mix = fits.normal_mixture(two_normals(rng, 2000), n_boot=30)
    assert not within(mix["mu2"], 1.0)


def test_normal_mixture_cluster_bootstrap_widens_errors_for_correlated_samples():
    """Samples repeated within clusters carry the information of the clusters only."""
    rng = np.random.default_rng(42)
    per = np.concatenate([rng.normal(0.2, 0.2, 150), rng.normal(1.4, 0.2, 150)])
    x = np.repeat(per, 20)
    cl = np.repeat(np.arange(per.size), 20)
    naive = fits.normal_mixture(x, 2, seed=1, n_boot=40)
    clus = fits.normal_mixture(x, 2, seed=1, n_boot=40, clusters=cl)
    assert clus["mu1"].value == naive["mu1"].value
    # 20 copies per cluster: the honest se is ~sqrt(20) = 4.5 x the naive one
    assert clus["mu1"].se > 2.5 * naive["mu1"].se


def test_z95_is_scipys_normal_quantile():
    from scipy import stats

    assert fits.Z95 == float(stats.norm.ppf(0.975))


@pytest.mark.parametrize("mean", [8.0, 15.0])
@pytest.mark.parametrize("step", [1.0, 2.5])
def test_lattice_ml_recovers_the_mean_of_sampled_exponential_stays(mean, step):
    """Stays of exponential duration sampled every `step` s (random phase; stays with no sample are
    never seen) are whole numbers of samples: the geometric likelihood recovers the mean within 2 se
    on [0, 35) and [35, inf), where the continuous fit is biased (8 s -> 8.6 s at 1 s, 9.7 s at 2.5 s)."""
    rng = np.random.default_rng(int(10 * mean + step))
    T = rng.exponential(mean, 300_000)
    N = np.floor(T / step + rng.uniform(size=T.size))
    tau = N[N >= 1] * step
    for lo, hi in ((0.0, 35.0), (35.0, np.inf)):
        e = fits.exp_mean_lattice(tau, lo, hi, step)
        assert abs(e.value - mean) < 2 * e.se, (lo, e)
    biased = fits.exp_mean_ml(tau, 0.0, 35.0)
    assert biased.value - mean > 10 * biased.se  # what the continuous fit does with the same data
    sp = fits.split_exponential(tau, 35.0, "ml", step=step)
    assert sp["tau_a"].value == fits.exp_mean_lattice(tau, 0.0, 35.0, step).value


def test_lattice_ml_refuses_durations_off_the_lattice():
    with pytest.raises(ValueError, match="not on the lattice of step 1 s"):
        fits.exp_mean_lattice([1.0, 2.5, 3.0], 0.0, 35.0, 1.0)


# --------------------------------------------------------------------------- #
# Spearman rank correlation (Fig. 9, entry distance vs tau)
# --------------------------------------------------------------------------- #
def test_spearman_bootstrap_is_scipys_row_by_row_bootstrap():
    """The vectorised statistic gives scipy's spearmanr on each resample: same se and CI as the
    row-by-row bootstrap with the same seed."""
    from scipy import stats

    rng = np.random.default_rng(501)
    x = rng.normal(size=400)
    y = 0.3 * x + rng.normal(size=400)
    y[:40] = np.round(y[:40])  # ties: average ranks
    e = fits.spearman(x, y, seed=9, n_resamples=200)
    ref = stats.bootstrap((x, y), lambda a, b: stats.spearmanr(a, b).statistic, paired=True, vectorized=False,
                          n_resamples=200, method="percentile", random_state=np.random.default_rng(9))
    assert e.value == pytest.approx(stats.spearmanr(x, y).statistic, abs=1e-14)
    assert e.se == pytest.approx(ref.standard_error, abs=1e-12)
    assert (e.ci_low, e.ci_high) == pytest.approx(
        (ref.confidence_interval.low, ref.confidence_interval.high), abs=1e-12
    )
    assert e.n == 400 and e.ci_low < e.value < e.ci_high


def test_spearman_recovers_a_known_rank_correlation():
    # bivariate normal with Pearson r: Spearman's rho = (6/pi) asin(r/2)
    rng = np.random.default_rng(502)
    r = 0.6
    x = rng.normal(size=3000)
    y = r * x + math.sqrt(1 - r * r) * rng.normal(size=3000)
    e = fits.spearman(x, y, seed=1, n_resamples=300)
    truth = 6 / math.pi * math.asin(r / 2)
    assert abs(e.value - truth) < 4 * e.se, (e, truth)


def test_memoised_fits_return_what_a_fresh_call_returns_and_see_every_changed_sample():
    rng = np.random.default_rng(601)
    x = two_normals(rng, 800)
    fits.normal_mixture.cache.clear()
    a = fits.normal_mixture(x, 2, seed=3, n_boot=20)
    b = fits.normal_mixture(x.copy(), 2, seed=3, n_boot=20)  # equal bytes: from the memo
    assert a == b and a is not b and len(fits.normal_mixture.cache) == 1
    fits.normal_mixture.cache.clear()
    assert fits.normal_mixture(x, 2, seed=3, n_boot=20) == a  # recomputed: the same
    y = x.copy()
    y[0] += 1e-9
    assert fits.normal_mixture(y, 2, seed=3, n_boot=20) != a  # one sample changed: a new fit
    assert fits.normal_mixture(x, 2, seed=4, n_boot=20) != a  # another seed: a new fit
    assert len(fits.normal_mixture.cache) == 3


def test_resampled_means_are_the_loop_of_single_resamples():
    """fits.resampled_means draws in blocks of rows: the same numbers as one resample at a time."""
    x = np.random.default_rng(1).exponential(10.0, 1234)
    a, b = np.random.default_rng(5), np.random.default_rng(5)
    loop = np.array([x[a.integers(0, len(x), len(x))].mean() for _ in range(300)])
    assert np.array_equal(fits.resampled_means(x, 300, b, chunk_values=50_000), loop)
    assert np.isnan(fits.resampled_means(np.zeros(0), 4, b)).all()


def test_stay_mean_and_its_replicates_at_once_equal_the_two_calls():
    """fits.survival.stay_mean_and_replicates (Fig. 5, the screening, the coarse-step scan) draws the
    rod resamples once: its estimate and replicates equal stay_mean's and stay_mean_replicates', also
    with censored stays, one rod, one stay or none."""
    from replicate.fits import survival

    rng = np.random.default_rng(3)
    for _ in range(60):
        n, k = int(rng.integers(0, 40)), int(rng.integers(1, 8))
        tau, rod = np.round(rng.exponential(10.0, n), 1), rng.integers(0, k, n)
        c = int(rng.integers(0, 3))
        ct, cr = np.round(rng.exponential(10.0, c), 1), rng.integers(0, k, c)
        for B in (2, 50):
            est, reps = survival.stay_mean_and_replicates(tau, rod, ct, cr, unit="s", n_resamples=B)
            assert repr(est) == repr(survival.stay_mean(tau, rod, ct, cr, unit="s", n_resamples=B))
            assert np.array_equal(reps, survival.stay_mean_replicates(tau, rod, ct, cr, n_resamples=B), equal_nan=True)


def test_level_crossings_of_every_replicate_equal_level_crossing_row_by_row():
    """fits.level_crossings (the replicates of level_crossing_estimate, all at once) gives each row's
    level_crossing exactly, +inf where a row never crosses: unsorted and tied x, non-finite x or y,
    rows already above the level at their first point, values equal to the level, no point at all."""
    from replicate.fits import estimators

    rng = np.random.default_rng(0)
    for _ in range(1500):
        m, B = int(rng.integers(0, 8)), int(rng.integers(0, 12))
        x = [rng.uniform(0, 100, m), np.sort(rng.uniform(0, 100, m)), np.round(rng.uniform(0, 5, m))][rng.integers(3)]
        if m and rng.random() < 0.2:
            x[rng.integers(0, m)] = rng.choice([np.nan, np.inf, -np.inf])
        Y = rng.uniform(0, 60, (B, m))
        if B and m:
            bad = rng.random((B, m)) < 0.15
            Y[bad] = rng.choice([np.nan, np.inf, -np.inf], bad.sum())
            Y[:, 0] = 40.0 if rng.random() < 0.3 else Y[:, 0]
            Y = np.round(Y) if rng.random() < 0.2 else Y
        level = float(rng.choice([37.0, 40.0, 10.0]))
        one = [estimators.level_crossing(x, row, level) for row in Y]
        assert np.array_equal(estimators.level_crossings(x, Y, level),
                              np.array([np.inf if c is None else c for c in one], dtype=float).reshape(-1))
