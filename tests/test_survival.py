"""Corner stays as survival data (replicate.fits.survival, issue 35): the Kaplan-Meier mean against
scipy's, censored stays kept, rods resampled, one seed per quantity, and the coverage of the 95 %
intervals on simulated rods whose true mean is known."""
import math

import numpy as np
import pytest
from scipy import stats

from replicate import events
from replicate.fits import survival as sv


def _rods(rng, n_rods, T, mean):
    """Back-to-back stays of lattice length ceil(Exp(mean)) on each rod of length T s; the stay
    running at T is right-censored at T - start (as replicate.events keeps it)."""
    tau, rod, ct, cr = [], [], [], []
    for r in range(n_rods):
        t = 0.0
        while True:
            d = math.ceil(rng.exponential(mean))
            if t + d > T:
                ct.append(T - t)
                cr.append(r)
                break
            tau.append(d)
            rod.append(r)
            t += d
    return np.array(tau, float), np.array(rod), np.array(ct, float), np.array(cr)


def test_the_kaplan_meier_mean_is_scipys_and_the_sample_mean_without_censoring():
    rng = np.random.default_rng(3)
    tau, rod, ct, cr = _rods(rng, 30, 400.0, 12.0)
    x, ev, inv, K = sv._observations(sv.as_stays(tau, rod, ct, cr))
    sf = stats.ecdf(stats.CensoredData(uncensored=tau, right=ct)).sf
    q = np.concatenate([[0.0], sf.quantiles])
    p = np.concatenate([[1.0], sf.probabilities])
    assert sv.km_area(x, ev, inv, K) == pytest.approx(np.sum(p[:-1] * np.diff(q)), rel=1e-12)
    x0, ev0, inv0, K0 = sv._observations(sv.as_stays(tau, rod, None, None))
    assert sv.km_area(x0, ev0, inv0, K0) == pytest.approx(tau.mean(), rel=1e-12)


def test_the_same_stays_give_the_same_interval_and_other_stays_another():
    rng = np.random.default_rng(4)
    tau, rod, ct, cr = _rods(rng, 20, 300.0, 10.0)
    a = sv.stay_mean(tau, rod, ct, cr, n_resamples=300)
    b = sv.stay_mean(tau.copy(), rod.copy(), ct.copy(), cr.copy(), n_resamples=300)
    assert (a.value, a.ci_low, a.ci_high, a.se) == (b.value, b.ci_low, b.ci_high, b.se)
    c = sv.stay_mean(tau[1:], rod[1:], ct, cr, n_resamples=300)
    assert c.ci_low != a.ci_low
    assert a.n == len(tau) and a.n_of == f"stays (20 rods; {len(ct)} right-censored)"


def test_rod_bootstrap_intervals_cover_the_true_mean():
    """95 % intervals of <tau> (Kaplan-Meier, censored stays kept, rods resampled) and of the tail's
    decay time tau_b (censored geometric ML) must cover the known values in 90-99 % of repeats.
    Truth: lattice stays ceil(Exp(m)), mean 1 / (1 - exp(-1/m)); the tail beyond any split decays
    with the same m (memoryless), on the lattice exactly m."""
    m = 15.0
    true_mean = 1.0 / (1.0 - math.exp(-1.0 / m))
    rng = np.random.default_rng(2026)
    cover_mean = cover_b = 0
    R = 200
    for _ in range(R):
        tau, rod, ct, cr = _rods(rng, 24, 500.0, m)
        e = sv.stay_mean(tau, rod, ct, cr, n_resamples=400, seed=int(rng.integers(2**32)))
        cover_mean += e.ci_low <= true_mean <= e.ci_high
        fit = sv.split_exponential_censored(tau, rod, ct, cr, 10.0, 1.0, 5.0, 400, seed=int(rng.integers(2**32)))
        cover_b += fit["tau_b"].ci_low <= m <= fit["tau_b"].ci_high
    assert 0.90 <= cover_mean / R <= 0.99, cover_mean / R
    assert 0.90 <= cover_b / R <= 0.99, cover_b / R


def test_dropping_the_censored_stays_would_bias_the_mean_low():
    """What keeping them is for: long rods' last stays are the long ones that a run's end cuts."""
    rng = np.random.default_rng(7)
    m = 40.0
    tau, rod, ct, cr = _rods(rng, 400, 200.0, m)
    true_mean = 1.0 / (1.0 - math.exp(-1.0 / m))
    kept = sv.stay_mean(tau, rod, ct, cr, n_resamples=200)
    assert kept.ci_low <= true_mean <= kept.ci_high
    assert tau.mean() < kept.ci_low  # the completed stays alone are biased short


def test_corner_stays_keep_the_stay_running_at_the_end_as_censored():
    t = np.arange(10.0)
    corner = np.array([-1, 0, 0, -1, -1, 1, 1, 1, 1, 1])
    s = events.corner_stays(t, corner)
    assert list(s.tau) == [2.0] and s.censored == 1
    assert list(s.right_tau) == [5.0] and list(s.right_corner) == [1]  # frames 5..9: at least 5 samples
    left = events.corner_stays(t, np.array([0, 0, -1, 1, 1, -1, -1, -1, -1, -1]))
    assert list(left.tau) == [2.0] and left.censored == 1 and len(left.right_tau) == 0  # left-censored: dropped


def test_the_tail_fit_says_when_it_does_not_fit():
    """A tail that is a mixture of two decays is not exponential: its goodness-of-fit p is small;
    a pure exponential tail's is not."""
    rng = np.random.default_rng(11)
    tau, rod, ct, cr = _rods(rng, 60, 4000.0, 20.0)
    pure = sv.split_exponential_censored(tau, rod, ct, cr, 35.0, 1.0, 5.0, 100)
    assert pure["gof_b"].value > 0.01
    mix = np.concatenate([np.ceil(rng.exponential(15.0, 6000)), np.ceil(rng.exponential(80.0, 1500))])
    fit = sv.split_exponential_censored(mix, rng.integers(0, 60, mix.size), [], [], 35.0, 1.0, 5.0, 100)
    assert fit["gof_b"].value < 1e-3


def test_the_vectorised_truncated_geometric_solve_is_brentqs():
    """tau_a's rod replicates solve E_q[k] = kbar for all replicates at once (bisection in q): the
    same m as exp_mean_lattice's brentq, to 1e-10."""
    from scipy import optimize

    from replicate.fits.exponential import _trunc_geom_mean

    kb = np.array([0.5, 3.0, 7.2, 12.0, 16.4])
    got = sv._trunc_geom_scale(kb, 34, 1.0)
    want = [-1.0 / math.log(optimize.brentq(lambda q, k=k: _trunc_geom_mean(q, 34) - k, 1e-12, 1 - 1e-12,
                                            xtol=1e-15)) for k in kb]
    np.testing.assert_allclose(got, want, rtol=1e-10)


def test_the_share_of_windows_in_one_stay_counts_them_one_by_one():
    """fig7's one_stay_share: on sampled corner records (Markov labels, one stay end rule: any exit),
    each rod's share of windows of m + 1 samples that lie inside one stay (the stay running at the
    rod's start not counted, as replicate.events drops it) equals the count made window by window."""
    rng = np.random.default_rng(5)
    dt, m, F = 1.0, 7, 400
    shares, tau, rod, ct, cr = [], [], [], [], []
    for r in range(6):
        lab = np.empty(F, int)
        lab[0] = -1
        for i in range(1, F):  # sticky labels: long runs in a corner, short ones outside
            stay = rng.random() < (0.93 if lab[i - 1] >= 0 else 0.6)
            lab[i] = lab[i - 1] if stay else (rng.integers(0, 4) if lab[i - 1] < 0 else -1)
        s = events.corner_stays(np.arange(F) * dt, lab)
        tau += list(s.tau)
        rod += [r] * len(s.tau)
        ct += list(s.right_tau)
        cr += [r] * len(s.right_tau)
        start = np.concatenate([[True], lab[1:] != lab[:-1]])
        run = np.cumsum(start)  # the run each sample is in; run 1 is the one the record starts in
        ok = [(lab[i] >= 0) and run[i] > 1 and run[i + m] == run[i] for i in range(F - m)]
        shares.append(np.mean(ok))
    a = {"stay_tau": np.array(tau, float), "stay_shard": np.array(rod), "cens_tau": np.array(ct, float),
         "cens_shard": np.array(cr)}
    est = sv.window_in_one_stay(a, np.full(6, F * dt), m * dt)
    assert est.n == 6 and 0 < est.value < 1
    np.testing.assert_allclose(est.value, np.mean(shares), rtol=1e-12)
