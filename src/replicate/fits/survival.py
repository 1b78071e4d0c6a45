"""Corner stays as survival data: <tau> with the stays still running at a run's end kept
as right-censored observations, the split exponential fits of P(tau) with censoring, and
confidence intervals by resampling whole rods (replicate.fits).

Why rods: consecutive stays of one rod are correlated through the way it goes round the chamber
(replicate.fits.units), and rods are independent by construction (each has its own
random stream, replicate.seeds), so a rod -- every stay it made, and its censored one -- is the
resampling unit.  Each replicate draws the rods with replacement (multinomial multiplicities), so
the interval reflects the number of rods as well as the number of stays.

Why one seed per quantity: the same stays measured in several figures (fig5, fig7, fig9,
corner_angle all measure <tau> at Pe = 13 from one run) must get the same interval, so the
resampling seed is derived from the data themselves (:func:`data_seed`), not from the figure.
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass

import numpy as np

from . import units as _units
from .estimators import NAN, Estimate, across_shards
from .exponential import exp_mean_lattice

#: the kind of stays with no rod labels (the readings' screening keeps tau arrays only): each stay its own
#: unit, as the search's committed record was computed; not the rule of replicate.fits.units, which is not
#: applied to them (issue 48 item 3: the screening to carry its rods, then the search rerun whole)
INDEPENDENT = "stays (resampled as independent)"


@dataclass(frozen=True)
class Stays:
    """A run's corner stays with their resampling units (replicate.fits.units): the completed stays'
    lengths ``tau`` and unit ``unit_of``, the stays still running at a rod's end (``cens_tau``,
    ``cens_unit_of``), the number of units ``k`` (None: the distinct labels), what they are (``kind``)
    and how they were chosen (``about``, for ``n_of``)."""

    tau: np.ndarray
    unit_of: np.ndarray
    cens_tau: np.ndarray
    cens_unit_of: np.ndarray
    k: int | None = None
    kind: str = "rods"
    about: str = ""

    def label(self, K: int) -> str:
        return self.about or f"{K} {self.kind}"


def as_stays(tau, rod=None, cens_tau=None, cens_rod=None) -> Stays:
    """``tau`` itself where it is a :class:`Stays`; else the arrays, their labels rods."""
    if isinstance(tau, Stays):
        return tau
    z = np.zeros(0)
    return Stays(np.asarray(tau, float), np.asarray(rod, np.int64),
                 np.asarray(z if cens_tau is None else cens_tau, float),
                 np.asarray(np.zeros(0, np.int64) if cens_rod is None else cens_rod, np.int64))


def data_seed(*arrays, salt: str = "") -> int:
    """A resampling seed that is a function of the data only (their bytes) and ``salt``."""
    h = hashlib.sha256(salt.encode())
    for a in arrays:
        a = np.ascontiguousarray(np.asarray(a, dtype=float))
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    return int.from_bytes(h.digest()[:8], "little")


def _observations(st: Stays):
    """Times, event flags and unit labels (0..K-1) of stays and censored stays, sorted by time with
    events before censorings at equal times (the Kaplan-Meier convention); K the number of units
    (``st.k``, empty units included, where it is given; else the distinct labels)."""
    tau, cens_tau = st.tau, st.cens_tau
    x = np.concatenate([tau, cens_tau])
    ev = np.concatenate([np.ones(tau.size, bool), np.zeros(cens_tau.size, bool)])
    lab = np.concatenate([st.unit_of, st.cens_unit_of])
    if st.k is None:
        labels, inv = np.unique(lab, return_inverse=True)
        K = labels.size
    else:
        inv, K = lab, int(st.k)
    order = np.lexsort((~ev, x))
    return x[order], ev[order], inv[order], K


def km_tables(x, ev, inv, K: int):
    """Per rod and distinct time: the events D, the observations O and the number at risk R, each
    (K, T), and the T distinct times: the Kaplan-Meier curve of any rod weighting follows from
    them by three matrix products (stays lie on the sampling lattice, so T is small)."""
    times, t_idx = np.unique(x, return_inverse=True)
    T = times.size
    D = np.zeros((K, T))
    O = np.zeros((K, T))
    np.add.at(D, (inv[ev], t_idx[ev]), 1.0)
    np.add.at(O, (inv, t_idx), 1.0)
    R = np.cumsum(O[:, ::-1], axis=1)[:, ::-1]  # at risk at each time: observed at or after it
    return times, D, O, R


def km_area(x, ev, inv=None, K: int | None = None, w=None) -> np.ndarray | float:
    """Area under the Kaplan-Meier survival curve up to the last observation with weight > 0.

    ``x`` times, ``ev`` event flags (False: right-censored), ``inv`` the rod of each (None: one
    rod), ``w`` (B, K) rod weights of B replicates (None: all 1, a float is returned).  With no
    censoring the area is the sample mean exactly (tests/test_fits.py checks it and the censored
    case against scipy.stats.ecdf).
    """
    x, ev = np.asarray(x, float), np.asarray(ev, bool)
    inv = np.zeros(len(x), np.int64) if inv is None else np.asarray(inv)
    K = int(inv.max()) + 1 if K is None else K
    if len(x) == 0:
        return NAN if w is None else np.full(np.shape(w)[0], NAN)
    times, D, O, R = km_tables(x, ev, inv, K)
    W = np.ones((1, K)) if w is None else np.asarray(w, float)
    Dw, Ow, Rw = W @ D, W @ O, W @ R
    with np.errstate(divide="ignore", invalid="ignore"):
        S = np.cumprod(np.where(Rw > 0, 1.0 - Dw / np.where(Rw > 0, Rw, 1.0), 1.0), axis=1)
    S_before = np.concatenate([np.ones((W.shape[0], 1)), S[:, :-1]], axis=1)
    dx = np.diff(np.concatenate([[0.0], times]))
    pos = Ow > 0
    last = pos.shape[1] - 1 - np.argmax(pos[:, ::-1], axis=1)  # the last time observed in the replicate
    keep = np.arange(pos.shape[1])[None, :] <= last[:, None]
    area = np.sum(S_before * dx[None, :] * keep, axis=1)
    area[~pos.any(axis=1)] = NAN
    return float(area[0]) if w is None else area


def rod_weights(n_rods: int, B: int, rng: np.random.Generator) -> np.ndarray:
    """(B, n_rods) multiplicities of rods drawn with replacement."""
    return rng.multinomial(n_rods, np.full(n_rods, 1.0 / n_rods), size=B).astype(float)


def stay_mean(tau, rod=None, cens_tau=None, cens_rod=None, unit: str = "s", n_resamples: int = 2000,
              seed: int | None = None) -> Estimate:
    """<tau> of corner stays: the Kaplan-Meier restricted mean (the area under the survival curve up
    to the longest observation), right-censored stays included; 95 % CI = percentiles of
    ``n_resamples`` resamples of whole rods; se = their sd.  ``seed`` None: :func:`data_seed` of the
    stays, so the same stays give the same interval wherever they are measured.

    Assumptions: rods independent; censoring independent of the stay's length given its start (the
    end of a run does not depend on the rod); a censored stay longer than every completed one would
    make the restricted mean a lower bound (``method`` says when the longest observation is censored).
    ``tau`` may be a :class:`Stays` (its units, rods or blocks, are resampled; the other arrays are
    then not given); no interval from fewer than 16 units (replicate.fits.units).
    Paper: <tau>(Pe), Fig. 5 and Sec. IV B.
    """
    return _stay_mean(as_stays(tau, rod, cens_tau, cens_rod), unit, n_resamples, seed)


def stay_mean_and_replicates(tau, rod=None, cens_tau=None, cens_rod=None, unit: str = "s", n_resamples: int = 2000,
                             seed: int | None = None) -> tuple[Estimate, np.ndarray]:
    """:func:`stay_mean` and :func:`stay_mean_replicates` of the same stays, the replicates drawn and
    evaluated once (the estimate's interval is made from them): for quantities built on several <tau>,
    such as the Pe at which <tau> reaches a level (Fig. 5).  Equal to calling the two."""
    st = as_stays(tau, rod, cens_tau, cens_rod)
    reps = stay_mean_replicates(st, n_resamples=n_resamples, seed=seed)
    return _stay_mean(st, unit, n_resamples, seed, reps), reps


def _stay_mean(st: Stays, unit, n_resamples, seed, reps=None) -> Estimate:
    """:func:`stay_mean`; ``reps``: its replicates where they are already drawn (None: drawn here)."""
    x, ev, inv, K = _observations(st)
    n_ev, n_c = int(ev.sum()), int((~ev).sum())
    independent = st.k is None and K == n_ev + n_c and K > 1
    n_of = (f"stays (resampled as independent; {n_c} right-censored)" if independent
            else f"stays ({st.label(K)}; {n_c} right-censored)")
    if n_ev < 2 or K < 2:
        v = km_area(x, ev, inv, K) if n_ev else NAN
        return Estimate(v, NAN, NAN, NAN, n_ev, unit, f"Kaplan-Meier mean: too few stays or rods (n={n_ev}, "
                        f"{K} rods): no error estimate", n_of=n_of, units=K)
    value = km_area(x, ev, inv, K)
    # the screening's stays (no rod labels): its interval as the record was computed, resting on no units
    K_units = 0 if st.kind == INDEPENDENT else K
    if K_units and not _units.enough(K):
        return Estimate(value, NAN, NAN, NAN, n_ev, unit, "Kaplan-Meier restricted mean of the stays; "
                        + _units.refusal("<tau>", K, st.kind), n_of=n_of, units=K)
    B = int(n_resamples)
    if reps is None:
        reps = stay_mean_replicates(st, n_resamples=B, seed=seed)
    reps = reps[np.isfinite(reps)]
    lo, hi = np.percentile(reps, [2.5, 97.5])
    tail = "; the longest observation is censored: a lower bound" if not ev[-1] else ""
    return Estimate(value, float(np.std(reps, ddof=1)), float(lo), float(hi), n_ev, unit,
                    f"Kaplan-Meier restricted mean of the stays, {n_c} right-censored kept as censored; "
                    f"bootstrap over {K} {'stays' if independent else st.kind}, {B} resamples, percentile 95% CI; "
                    f"se = bootstrap sd; n = completed stays{tail}",
                    n_of=n_of, units=K_units)


def _trunc_geom_scale(kbar: np.ndarray, K: int, step: float) -> np.ndarray:
    """m = -step / log q for each mean ``kbar`` of the geometric law truncated to k < K: the ML
    equation E_q[k] = kbar (replicate.fits.exponential._trunc_geom_mean) solved for all replicates at
    once by bisection in q (the truncated mean rises monotonically in q; 0 < kbar < (K-1)/2)."""
    lo = np.full(kbar.shape, 1e-12)
    hi = np.full(kbar.shape, 1.0 - 1e-12)
    for _ in range(60):  # 2^-60: below float resolution of q
        q = 0.5 * (lo + hi)
        mean = q / (1.0 - q) - K * q**K / (1.0 - q**K)
        up = mean < kbar
        lo = np.where(up, q, lo)
        hi = np.where(up, hi, q)
    return -step / np.log(0.5 * (lo + hi))


def stay_mean_replicates(tau, rod=None, cens_tau=None, cens_rod=None, n_resamples: int = 1000,
                         seed: int | None = None) -> np.ndarray:
    """The unit-resampled replicates of :func:`stay_mean` (the same draws for the same data and
    ``n_resamples``): for quantities built on several <tau>, such as the Pe at which <tau> reaches a
    level (Fig. 5)."""
    st = as_stays(tau, rod, cens_tau, cens_rod)
    x, ev, inv, K = _observations(st)
    if K < 1 or not ev.any():
        return np.full(int(n_resamples), NAN)
    seed = data_seed(st.tau, st.unit_of, x, salt="stay_mean") if seed is None else seed
    return km_area(x, ev, inv, K, rod_weights(K, int(n_resamples), np.random.default_rng(seed)))


def _geom_gof(k: np.ndarray, q: float, K: float, per_bin: int) -> tuple[float, int]:
    """Pearson chi^2 p-value of lattice counts k (0, 1, ...) against the geometric law (1-q) q^k,
    truncated to k < K: bins of ``per_bin`` lattice points, merged from the far end until every bin
    expects >= 5; dof = bins - 2.  Returns (p, dof); (nan, dof) with fewer than 3 bins."""
    from scipy import stats

    n = k.size
    trunc = 1.0 - q**K if math.isfinite(K) else 1.0
    top = int(K) if math.isfinite(K) else int(k.max()) + 1 if n else 1
    edges = list(range(0, top, per_bin)) + [top]
    obs = np.histogram(k, bins=edges)[0].astype(float)
    exp_ = np.array([(q ** a - q ** b) for a, b in zip(edges[:-1], edges[1:])]) / trunc * n
    if not math.isfinite(K):
        exp_[-1] = n * q ** edges[-2]  # the last bin is open: [a, inf)
    o, e = list(obs), list(exp_)
    while len(e) > 1 and e[-1] < 5:
        last_e, last_o = e.pop(), o.pop()
        e[-1] += last_e
        o[-1] += last_o
    dof = len(e) - 2
    if dof < 1:
        return NAN, dof
    chi2 = float(np.sum((np.array(o) - np.array(e)) ** 2 / np.array(e)))
    return float(stats.chi2.sf(chi2, dof)), dof


def split_exponential_censored(tau, rod=None, cens_tau=None, cens_rod=None, split: float = 35.0, step: float = 1.0,
                               bin_width: float = 5.0, n_resamples: int = 1000,
                               seed: int | None = None) -> dict[str, Estimate]:
    """The split exponential fits of P(tau) on the sampling lattice (replicate.fits.exp_mean_lattice)
    with censoring and rod-resampled intervals.

    ``tau_a``: the truncated geometric ML on [0, split) (a stay censored before ``split`` may end on
    either side of it: dropped and counted).  ``tau_b``: the geometric ML on [split, inf) with the
    stays censored beyond ``split`` as censored observations, q = S / (n_events + S), S the sum of
    lattice counts above ``split`` over events and censorings.  CIs: percentiles of ``n_resamples``
    resamples of whole rods (se their sd).  ``gof_a``, ``gof_b``: the Pearson chi^2 p-value of each
    fit against the lattice counts in bins of ``bin_width`` (a small p: the piece is not exponential).
    ``tau`` may be a :class:`Stays` (its units resampled); no interval from fewer than 16 units.
    Paper: Fig. 9(c,d), tau_a and tau_b over tau < 35 s and tau >= 35 s.
    """
    st = as_stays(tau, rod, cens_tau, cens_rod)
    x, ev, inv, Kr = _observations(st)
    N = np.rint(x / step)
    n_lo = max(1, math.ceil(split / step - 1e-9))
    a_ev = ev & (N < n_lo)
    b_obs = N >= n_lo
    dropped = int(np.sum(~ev & (N < n_lo)))
    per_bin = max(1, int(round(bin_width / step)))
    out = {}
    seed = data_seed(st.tau, st.unit_of, x, salt="split_exponential") if seed is None else seed
    rng = np.random.default_rng(seed)
    ok_units = _units.enough(Kr)
    W = rod_weights(Kr, int(n_resamples), rng) if Kr >= 2 and ok_units else np.zeros((0, Kr))
    n_of = f"stays ({st.label(Kr)})"
    kind = st.kind
    # tau_a: truncated geometric on k = N - 1 < n_lo - 1
    ka = N[a_ev] - 1
    Ka = n_lo - 1
    pa = exp_mean_lattice(x[ev], 0.0, split, step)
    if math.isfinite(pa.value) and W.shape[0] > 1:
        s_k = np.bincount(inv[a_ev], ka, minlength=Kr)
        c_k = np.bincount(inv[a_ev], minlength=Kr).astype(float)
        kbar = (W @ s_k) / np.maximum(W @ c_k, 1e-300)
        reps = _trunc_geom_scale(kbar[(kbar > 0) & (kbar < 0.5 * (Ka - 1))], Ka, step)
        lo, hi = np.percentile(reps, [2.5, 97.5])
        qa = math.exp(-step / pa.value)
        p, dof = _geom_gof(ka, qa, Ka, per_bin)
        out["tau_a"] = Estimate(pa.value, float(np.std(reps, ddof=1)), float(lo), float(hi), pa.n, "s",
                                f"ML truncated geometric on the sampling lattice [0, {split:g}) s; "
                                f"bootstrap over {Kr} {kind}, {len(reps)} resamples, percentile 95% CI; "
                                f"{dropped} stays censored below {split:g} s dropped", n_of=n_of, units=Kr)
        out["gof_a"] = Estimate(p, NAN, NAN, NAN, pa.n, "",
                                f"Pearson chi^2 p-value of the tau_a fit, bins of {bin_width:g} s, {dof} dof; "
                                "no error estimate (a test statistic)", n_of="stays")
    elif math.isfinite(pa.value) and not ok_units:
        out["tau_a"] = Estimate(pa.value, NAN, NAN, NAN, pa.n, "s",
                                f"ML truncated geometric on the sampling lattice [0, {split:g}) s; "
                                + _units.refusal("tau_a", Kr, kind), n_of=n_of, units=Kr)
        out["gof_a"] = Estimate(NAN, NAN, NAN, NAN, pa.n, "", "no interval for tau_a: no goodness of fit either")
    else:
        out["tau_a"] = pa
        out["gof_a"] = Estimate(NAN, NAN, NAN, NAN, pa.n, "", "no tau_a fit: no error estimate")
    # tau_b: geometric with censoring on k = N - n_lo >= 0
    kb_all = N - n_lo
    n_e = int(np.sum(ev & b_obs))
    S = float(np.sum(kb_all[b_obs]))
    n_cb = int(np.sum(~ev & b_obs))
    if n_e == 0 or S <= 0:
        out["tau_b"] = Estimate(NAN, NAN, NAN, NAN, n_e, "s", f"ML geometric on [{split:g}, inf): "
                                "no stays beyond the split: no error estimate", n_of=n_of)
        out["gof_b"] = Estimate(NAN, NAN, NAN, NAN, n_e, "", "no tau_b fit: no error estimate")
        return out
    q = S / (n_e + S)
    m = -step / math.log(q)
    how = (f"bootstrap over {Kr} {kind}, {W.shape[0]} resamples, percentile 95% CI" if ok_units
           else _units.refusal("tau_b", Kr, kind))
    if W.shape[0] > 1:
        s_b = np.bincount(inv[b_obs], kb_all[b_obs], minlength=Kr)
        e_b = np.bincount(inv[ev & b_obs], minlength=Kr).astype(float)
        Sw, Ew = W @ s_b, W @ e_b
        ok = (Ew > 0) & (Sw > 0)
        reps = -step / np.log(Sw[ok] / (Ew[ok] + Sw[ok]))
        lo, hi = np.percentile(reps, [2.5, 97.5])
        se = float(np.std(reps, ddof=1))
    else:
        lo = hi = se = NAN
    out["tau_b"] = Estimate(m, se, float(lo), float(hi), n_e, "s",
                            f"ML geometric on the sampling lattice [{split:g}, "
                            f"inf) s with {n_cb} right-censored stays kept as censored; {how}; "
                            "n = completed stays in the tail", n_of=f"stays ({st.label(Kr)}; {n_cb} censored)",
                            units=Kr)
    p, dof = _geom_gof(kb_all[ev & b_obs], q, math.inf, per_bin)
    out["gof_b"] = Estimate(p, NAN, NAN, NAN, n_e, "",
                            f"Pearson chi^2 p-value of the tau_b fit (completed stays), bins of {bin_width:g} s, "
                            f"{dof} dof; no error estimate (a test statistic)", n_of="stays")
    return out


def stays_of(a: dict, series=None) -> Stays:
    """The stays of an analysis dict (replicate.analysis) with their resampling units by the rule of
    replicate.fits.units: the run's rods where it has 16, else blocks of each rod (``series``: the
    per-stay values whose correlation sets the block length; default the stays' lengths).  Stays
    without rod labels (the readings' screening keeps tau arrays only) are each their own resampling
    unit, and have no censored stays: the i.i.d. bootstrap of the stays (not the rule: issue 48)."""
    tau = np.asarray(a["stay_tau"], float)
    if "stay_shard" not in a:
        return Stays(tau, np.arange(len(tau)), np.zeros(0), np.zeros(0, np.int64), kind=INDEPENDENT)
    u = _units.stay_units(a, series)
    return Stays(tau, u.of, np.asarray(a.get("cens_tau", np.zeros(0)), float), u.of_censored, u.k, u.kind,
                 u.describe())


def window_in_one_stay(a: dict, span_s, window_s: float, unit: str = "") -> Estimate:
    """Share of a rod's ``window_s``-long windows that lie wholly inside one corner stay: the chance
    that a trajectory of that length, started at a random time after the burn-in, never leaves the
    corner it is in (Fig. 7(a)'s "trapped indefinitely", read for a ``window_s`` trajectory).

    A stay of length tau holds max(0, tau - window_s) window starts, of the span_s - window_s a rod
    observed for span_s has; the stays still running at a rod's ends (censored) count with their
    observed part, which is exact for windows inside the observed span; the stay already running at a
    rod's first sample is not counted (replicate.events drops it), so the share is a lower bound by at
    most max(0, that stay - window_s) / (span_s - window_s) per rod.  One value per rod; their
    mean, se and t CI (:func:`replicate.fits.across_shards`: rods are independent).  ``span_s``: each
    rod's observed time (frames x sample interval), indexed by the rod labels of :func:`stays_of`."""

    st = stays_of(a) if "stay_shard" not in a else Stays(
        np.asarray(a["stay_tau"], float), np.asarray(a["stay_shard"], np.int64),
        np.asarray(a.get("cens_tau", np.zeros(0)), float), np.asarray(a.get("cens_shard", np.zeros(0)), np.int64))
    tau, rod, ctau, crod = st.tau, st.unit_of, st.cens_tau, st.cens_unit_of
    span = np.asarray(span_s, float)
    held = np.zeros(len(span))
    np.add.at(held, np.asarray(rod, np.int64), np.maximum(0.0, tau - window_s))
    np.add.at(held, np.asarray(crod, np.int64), np.maximum(0.0, np.asarray(ctau, float) - window_s))
    starts = span - window_s
    share = np.where(starts > 0, held / np.where(starts > 0, starts, 1.0), np.nan)
    return across_shards(share, unit, f"share of {window_s:g}-s windows inside one stay, "
                         "per rod (censored stays by their observed part)")
