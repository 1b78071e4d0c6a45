"""Corner trapping beyond the paper: the statistics the corner-angle study and the D_t = 0 escape study
measure (``figures.corner_angle``, ``figures.corner_escapes``).  Angles in rad, times in s.

- :func:`at_corner`: one corner's stays (and their psi_c samples) out of a run's analysis.
- :func:`first_exits`: when rods started at a vertex first leave its corner region.
- :func:`trapped_share`: the share of stays that last at least a time (the trapping probability),
  with a Wilson interval, overall and by arrival heading.
- :func:`transition_width`: how sharply <tau> falls between two angles.
- :func:`escape_rate`: the escape rate from first exit times with right-censoring (exponential MLE).
- :func:`vertex_heading_diffusion`: the heading's diffusion coefficient while the head sits at the
  vertex.
"""
from __future__ import annotations

import math

import numpy as np

from .fits import Estimate, wilson
from .observables import axis_of


def at_corner(a: dict, k: int) -> dict:
    """The analysis ``a`` restricted to the stays at corner ``k`` (an index into ``Chamber.corners``)
    and to the psi_c samples of those stays; every other key as it is (the censored count and the
    region counts are the whole chamber's)."""
    keep = np.asarray(a["stay_corner"]) == k
    out = dict(a)
    for key in a:
        if key.startswith("stay_"):
            out[key] = np.asarray(a[key])[keep]
    new_index = np.cumsum(keep) - 1  # old stay index -> its index among the kept
    sample = keep[np.asarray(a["psic_stay"], dtype=np.int64)] if len(a["psic_stay"]) else np.zeros(0, bool)
    for key in a:
        if key.startswith("psic_"):
            out[key] = np.asarray(a[key])[sample]
    out["psic_stay"] = new_index[np.asarray(a["psic_stay"], dtype=np.int64)[sample]] if sample.any() else np.zeros(0)
    return out


def first_exits(frames: list, vertex_xy, d_c: float) -> tuple[np.ndarray, np.ndarray]:
    """First time (s) each rod's head is farther than d_c from the vertex (NaN: never), and the share
    of rods still within d_c at each frame.  ``frames``: one dict per rod (t, centre, theta, length)."""

    head = np.stack([lane["centre"] + 0.5 * lane["length"][:, None] * axis_of(lane["theta"]) for lane in frames], 1)
    out = np.hypot(head[..., 0] - vertex_xy[0], head[..., 1] - vertex_xy[1]) > d_c  # (F, L)
    left = out.any(0)
    t = frames[0]["t"]
    first = np.where(left, t[np.argmax(out, axis=0)], np.nan)
    still = (np.cumsum(out, axis=0) == 0).mean(1)
    return first, still


def trapped_share(tau: np.ndarray, min_s: float) -> Estimate:
    """The share of stays lasting at least ``min_s`` (the trapping probability), Wilson 95 % CI."""
    tau = np.asarray(tau)
    return wilson(int(np.sum(tau >= min_s)), len(tau), "", f"stays lasted >= {min_s:g} s; Wilson 95 % CI")


def transition_width(alpha_deg, log_tau, log_se, lo: float = 0.2, hi: float = 0.8, n_draws: int = 4000,
                     seed: int = 0) -> Estimate:
    """Angular width (degrees) over which ln<tau> falls from ``lo`` to ``hi`` of its whole fall between
    the first and the last angle of ``alpha_deg`` (ascending), by linear interpolation between the
    measured angles: the 20-80 % width of the step.  Its CI: the same width for draws of every
    ln<tau> from its normal approximation (se ``log_se``), percentiles of the draws; a draw whose fall
    is not monotone enough to cross a level takes the whole span (the width is then bounded by the
    grid: the CI says how sharp the step is resolved, never sharper than the grid spacing allows)."""
    a = np.asarray(alpha_deg, float)
    y = np.asarray(log_tau, float)
    s = np.asarray(log_se, float)
    if len(a) < 3 or not np.all(np.isfinite(y)) or not np.all(np.isfinite(s)):
        return Estimate(math.nan, math.nan, math.nan, math.nan, len(a), "deg", "not measurable: <tau> missing")

    def width(v):
        f = (v[0] - v) / (v[0] - v[-1]) if v[0] != v[-1] else np.zeros_like(v)
        out = []
        for level in (lo, hi):
            above = np.flatnonzero(f >= level)
            if not len(above) or above[0] == 0:
                return a[-1] - a[0]
            j = above[0]
            out.append(a[j - 1] + (level - f[j - 1]) / (f[j] - f[j - 1]) * (a[j] - a[j - 1]))
        return out[1] - out[0]

    w = width(y)
    if not y[0] - y[-1] > 2 * math.hypot(s[0], s[-1]):
        return Estimate(math.nan, math.nan, math.nan, math.nan, len(a), "deg",
                        f"not measurable: ln<tau> falls by {y[0] - y[-1]:.2g} from {a[0]:g} to {a[-1]:g} deg, "
                        "within 2 se: no step")
    rng = np.random.default_rng(seed)
    draws = np.array([width(y + s * rng.standard_normal(len(y))) for _ in range(n_draws)])
    return Estimate(
        float(w),
        float(np.std(draws, ddof=1)),
        float(np.percentile(draws, 2.5)),
        float(np.percentile(draws, 97.5)),
        len(a),
        "deg",
        f"{lo:.0%}-{hi:.0%} width of the fall of ln<tau> from {a[0]:g} to {a[-1]:g} deg "
        f"(interpolated between {len(a)} angles; CI from {n_draws} normal draws of each ln<tau>); "
        f"resolved no finer than the spacing of the angles ({np.min(np.diff(a)):g} deg at the least)",
    )


def arrival_explained(ref: dict, here: dict, seed: int, n_draws: int = 4000) -> Estimate:
    """How much of the fall of the trapping probability from a reference corner (90 degrees) to this
    one the arrival heading explains.  ``ref`` and ``here``: counts ``n_in``, ``k_in`` (arrivals in
    the holding cone, trapped among them), ``n_out``, ``k_out``.  If only the arrivals changed, this
    corner would trap with P_pred = p_in(here) P(trap | in, ref) + (1 - p_in(here)) P(trap | out, ref);
    the share explained is (P_ref - P_pred) / (P_ref - P_here) (1: the arrival heading is the whole
    fall; 0: none of it).  CI: percentiles over draws of every share from its Jeffreys beta
    posterior (the counts are independent binomials)."""

    def share(rng, k, n, size):
        return rng.beta(k + 0.5, n - k + 0.5, size) if size else (k + 0.5) / (n + 1.0)

    def explained(rng, size=None):
        t_in, t_out = share(rng, ref["k_in"], ref["n_in"], size), share(rng, ref["k_out"], ref["n_out"], size)
        n_ref, n_here = ref["n_in"] + ref["n_out"], here["n_in"] + here["n_out"]
        p_ref = share(rng, ref["k_in"] + ref["k_out"], n_ref, size)
        p_here = share(rng, here["k_in"] + here["k_out"], n_here, size)
        q_in = share(rng, here["n_in"], n_here, size)
        pred = q_in * t_in + (1 - q_in) * t_out
        return (p_ref - pred) / (p_ref - p_here)

    counts = (ref["n_in"], ref["n_out"], here["n_in"] + here["n_out"])
    k_ref, k_here = ref["k_in"] + ref["k_out"], here["k_in"] + here["k_out"]
    n_ref, n_here = ref["n_in"] + ref["n_out"], here["n_in"] + here["n_out"]
    if min(counts) == 0 or k_ref / n_ref - k_here / n_here <= 2 * math.sqrt(
        (k_ref + 0.5) / n_ref**2 + (k_here + 0.5) / n_here**2
    ):
        return Estimate(math.nan, math.nan, math.nan, math.nan, n_here, "",
                        "not measurable: no arrivals on one side of the cone, "
                        "or no fall of the trapping probability beyond 2 se")
    rng = np.random.default_rng(seed)
    draws = explained(rng, n_draws)
    value = float(explained(rng))
    return Estimate(value, float(np.std(draws, ddof=1)), float(np.percentile(draws, 2.5)),
                    float(np.percentile(draws, 97.5)), n_here, "",
                    "share of the fall of P(stay >= split) from the reference corner explained by the arrival heading "
                    "(P_pred from this corner's arrivals and the reference's P(trap | in/out)); "
                    f"Jeffreys beta draws ({n_draws}), percentile CI; n = this corner's stays")


def escape_rate(first: np.ndarray, duration: float) -> dict:
    """Escape rate (1/s) of rods from first exit times ``first`` (NaN: still in at ``duration``):
    the exponential MLE with right-censoring, lambda = k / (total time at risk), exact 95 % CI from
    2 lambda T ~ chi^2 (lower: 2k, upper: 2k + 2 degrees of freedom), and the mean escape time
    1/lambda with the reciprocal interval; plus the Kaplan-Meier survival (scipy.stats.ecdf on
    CensoredData) for the plot, which shows how far the exponential describes it."""
    from scipy import stats  # lazily: importing the figure registry need not load scipy.stats (~1 s)
    first = np.asarray(first, float)
    done = np.isfinite(first)
    k, n = int(done.sum()), len(first)
    T = float(np.sum(np.where(done, first, duration)))
    lam = k / T
    lo = stats.chi2.ppf(0.025, 2 * k) / (2 * T) if k else 0.0
    hi = stats.chi2.ppf(0.975, 2 * k + 2) / (2 * T)
    what = f"{k} of {n} rods left within {duration:g} s; exponential MLE with right-censoring, exact chi^2 95 % CI"
    rate = Estimate(lam, lam / math.sqrt(k) if k else math.nan, float(lo), float(hi), n, "1/s", what)
    mean = Estimate(
        1 / lam if k else math.nan,
        1 / lam / math.sqrt(k) if k else math.nan,
        float(1 / hi),
        float(1 / lo) if k else math.inf,
        n,
        "s",
        "1 / escape rate; " + what,
    )
    data = stats.CensoredData(uncensored=first[done], right=np.full(n - k, duration))
    km = stats.ecdf(data).sf
    return {"rate": rate, "mean": mean, "km_t": km.quantiles, "km_s": km.probabilities}


def vertex_heading_diffusion(t: np.ndarray, theta: np.ndarray, head: np.ndarray, vertex: np.ndarray,
                             within_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """The heading increments of one rod between consecutive frames with the head within
    ``within_mm`` of the vertex in both: (squared increments (rad^2), their time steps (s)); the
    heading's diffusion coefficient there is mean(d theta^2) / (2 dt)."""
    d = np.hypot(head[:, 0] - vertex[0], head[:, 1] - vertex[1]) < within_mm
    both = d[:-1] & d[1:]
    dth = np.angle(np.exp(1j * np.diff(np.asarray(theta, float))))[both]  # increments wrapped to (-pi, pi]
    return dth**2, np.diff(np.asarray(t, float))[both]
