"""The one rule for every interval the project reports: resample independent units, and enough of them.

**The rule** (issue 48; docs/model.md, "Uncertainties"):

1. A run's rods are the resampling unit where it has at least :data:`MIN_UNITS` of them: rods are
   independent by construction (each has its own random stream, replicate.seeds).
2. Otherwise each rod's analysed time is cut into consecutive blocks, each at least
   :data:`BLOCK_TIMES` integrated autocorrelation times long (:func:`integrated_time`, measured on the
   very series that is resampled: the stays' lengths for <tau> and the P(tau) fits, each stay's mean
   psi_c for the moments of P(psi_c)), the blocks of a rod all of one length; the blocks are then the
   units.
3. Fewer than :data:`MIN_UNITS` units, rods or blocks: no interval.  The estimate keeps its value and
   says why it has no interval (``method`` names the quantity, the units and the minimum); the scorecard
   reads such a number as not evaluable.  :func:`require` raises instead, for callers that must have one.

Why 16: a percentile bootstrap over K clusters has at most C(2K-1, K) distinct resamples and its
interval is the spread of K numbers: 2 rods give 3 resamples and an interval that is the range of the
two (the sensitivity study before this rule).  16 is the guide's floor (docs/development.md); the
units used are written beside every number (``units`` and ``n_of`` in the metrics files), and
tests/test_units.py reads every metrics file of a build and finds none below it.
"""
from __future__ import annotations

import math

import numpy as np

#: fewest independent units an interval may rest on (DEVELOPERS' guide; the rule above)
MIN_UNITS = 16
#: a block is at least this many integrated autocorrelation times of the resampled series long
BLOCK_TIMES = 5.0
#: Sokal's window constant: the autocorrelation sum is cut at the first lag M >= C tau_int(M)
SOKAL_C = 5.0


class TooFewUnits(ValueError):
    """An interval asked for from fewer than :data:`MIN_UNITS` independent units."""


def refusal(quantity: str, k: int, kind: str) -> str:
    """The message of an interval refused for ``quantity``, which has ``k`` units of ``kind``."""
    return (f"no interval for {quantity}: {k} independent {kind}, fewer than the {MIN_UNITS} the rule asks for "
            "(rods where a run has 16, else blocks of each rod >= 5 integrated autocorrelation times: "
            "replicate.fits.units)")


def enough(k: int) -> bool:
    return int(k) >= MIN_UNITS


def require(k: int, quantity: str, kind: str) -> None:
    """Raise :class:`TooFewUnits`, naming ``quantity``, where ``k`` < :data:`MIN_UNITS`."""
    if not enough(k):
        raise TooFewUnits(refusal(quantity, k, kind))


def integrated_time(series) -> float:
    """Integrated autocorrelation time (in steps of the series, >= 1 for a positively correlated one)
    of a stationary process observed as several independent series (one per rod): the autocovariances
    of the series, each about its own mean, pooled by the number of pairs at each lag, normalised by
    the pooled variance, and summed, tau = 1 + 2 sum_{t=1}^{M} rho(t), with Sokal's automatic window
    (the smallest M >= :data:`SOKAL_C` tau(M); A. Sokal, *Monte Carlo methods in statistical
    mechanics*, 1997, Sec. 3).  At least 1 (a negatively correlated series is not given blocks shorter
    than one step); 1 where no series has 4 values."""
    parts = [np.asarray(s, float) for s in series]
    parts = [s[np.isfinite(s)] for s in parts]
    parts = [s for s in parts if s.size >= 4]
    if not parts:
        return 1.0
    n = max(s.size for s in parts)
    acc = np.zeros(n)
    pairs = np.zeros(n)
    for s in parts:
        x = s - s.mean()
        m = x.size
        f = np.fft.rfft(x, 2 * m)
        acc[:m] += np.fft.irfft(f * np.conj(f), 2 * m)[:m]
        pairs[:m] += np.arange(m, 0, -1)
    if acc[0] <= 0:
        return 1.0
    rho = (acc / np.maximum(pairs, 1)) / (acc[0] / pairs[0])
    tau = 2.0 * np.cumsum(rho) - 1.0
    lags = np.arange(n)
    cut = np.flatnonzero(lags >= SOKAL_C * tau)
    t = float(tau[cut[0]] if cut.size else tau[-1])
    return max(1.0, t) if math.isfinite(t) else 1.0


def rod_blocks(span_s: np.ndarray, length_s: float) -> np.ndarray:
    """Blocks per rod: each rod's analysed span cut into the most equal blocks of at least ``length_s``
    (at least one block per rod, of its whole span, where the span is shorter)."""
    span = np.asarray(span_s, float)
    return np.maximum(1, np.floor(span / length_s + 1e-9)).astype(np.int64)


def block_labels(rod: np.ndarray, t: np.ndarray, t_first: np.ndarray, span_s: np.ndarray,
                 n_blocks: np.ndarray) -> np.ndarray:
    """The unit (0 .. sum(n_blocks) - 1) of every event at time ``t`` of rod ``rod``: rod r's blocks are
    n_blocks[r] equal parts of its span from t_first[r], numbered after the blocks of the rods before."""
    rod = np.asarray(rod, np.int64)
    offset = np.concatenate([[0], np.cumsum(n_blocks)[:-1]])
    width = np.asarray(span_s, float)[rod] / n_blocks[rod]
    b = np.floor((np.asarray(t, float) - np.asarray(t_first, float)[rod]) / np.where(width > 0, width, 1.0))
    return offset[rod] + np.clip(b, 0, n_blocks[rod] - 1).astype(np.int64)


class Units:
    """The resampling units of one run's events (its stays), by the rule: what each event belongs to
    (``of``; ``of_censored`` for the stays still running at a rod's end), how many units there are
    (``k``; empty units count: a rod or block with no stay is still a draw of the run), what they are
    (``kind``: 'rods' or 'blocks'), and where blocks, their length and the measured correlation time."""

    def __init__(self, of, of_censored, k: int, kind: str, block_s: float = math.nan, tau_int: float = math.nan):
        self.of = np.asarray(of, np.int64)
        self.of_censored = np.asarray(of_censored, np.int64)
        self.k = int(k)
        self.kind = kind
        self.block_s = float(block_s)
        self.tau_int = float(tau_int)

    def describe(self) -> str:
        if self.kind == "blocks":
            return (f"{self.k} blocks of >= {self.block_s:.0f} s (5 x tau_int = {self.tau_int:.2f} events of the "
                    "resampled series)")
        return f"{self.k} {self.kind}"


def stay_units(a: dict, series=None) -> Units:
    """The units of the stays of analysis ``a`` (replicate.analysis: stay_shard, stay_t0, cens_shard,
    rod_t_first, rod_t_last): its rods where it has :data:`MIN_UNITS`, else blocks of each rod whose
    length is :data:`BLOCK_TIMES` integrated autocorrelation times of ``series`` (one value per stay, in
    the analysis' order; default the stays' lengths), measured over each rod's stays in time order and
    turned into seconds by the rod-seconds per stay."""
    rod = np.asarray(a["stay_shard"], np.int64)
    crod = np.asarray(a.get("cens_shard", np.zeros(0)), np.int64)
    t_first = np.asarray(a["rod_t_first"], float)
    t_last = np.asarray(a["rod_t_last"], float)
    R = t_first.size
    if R >= MIN_UNITS:
        return Units(rod, crod, R, "rods")
    span = np.maximum(t_last - t_first, 0.0)
    t0 = np.asarray(a["stay_t0"], float)
    values = np.asarray(a["stay_tau"] if series is None else series, float)
    order = np.lexsort((t0, rod))
    series_by_rod = [values[order][rod[order] == r] for r in range(R)]
    tau = integrated_time(series_by_rod)
    per_stay = span.sum() / max(1, rod.size)
    length = BLOCK_TIMES * tau * per_stay
    n_blocks = rod_blocks(span, length)
    ctau = np.asarray(a.get("cens_tau", np.zeros(0)), float)
    cstart = np.clip(t_last[crod] - ctau, t_first[crod], t_last[crod]) if crod.size else np.zeros(0)
    return Units(block_labels(rod, t0, t_first, span, n_blocks),
                 block_labels(crod, cstart, t_first, span, n_blocks) if crod.size else np.zeros(0, np.int64),
                 int(n_blocks.sum()), "blocks", length, tau)


def psic_units(a: dict) -> Units:
    """The units of the stays of ``a`` for the psi_c samples (each sample belongs to its stay's unit):
    :func:`stay_units` with the series each stay's mean psi_c (stays with no sample left out of the
    correlation's measurement), whose correlation (the side the rod arrives from: lag-1 correlation 0.73
    at Pe 13, 0.02 at lag 20 stays) is far longer than that of the stays' lengths."""
    n = len(a["stay_tau"])
    stay = np.asarray(a["psic_stay"], np.int64)
    cnt = np.bincount(stay, minlength=n).astype(float)
    tot = np.bincount(stay, np.asarray(a["psic_value"], float), minlength=n)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(cnt > 0, tot / np.where(cnt > 0, cnt, 1.0), np.nan)
    return stay_units(a, mean)
