"""The coarse-step family against the time step (target ``coarse_step``).

For three readings fixed before the numbers -- ``slide_excess`` / ``excess`` (the search's example
coarse reading; its two realisations of the head rule take the same steps, replicate.dev.realisation)
and ``slide_excess`` / ``zero_normal`` (per-wall corner normals) under each realisation of the head
rule (``exact``, ``single_correction``) -- <tau> at Pe 8, 13, 20 and 30 in the 40 mm square, sampled
every step, any exit ending a stay, d_c 3 mm, at dt = 0.1 ... 4 s (v_r dt from 0.012 to 0.46 l_r).
Per (reading, dt): <tau>(Pe 13) with its rod-bootstrap CI, tau_a and tau_b of Pe 13's stays
(replicate.fits.split_exponential_censored, split 35 s, Fig. 9(c,d)), and the Pe at which <tau>
reaches 37 s (Sec. IV B; linear interpolation in the four Pe, CI from the rod-resampled replicates,
replicate.fits.level_crossing_estimate).  Each (reading, dt, Pe) has its own SeedSequence, spawned
from the config's seed.  :func:`window` says at which dt a reading calibrates (the scorecard's rule on
the CIs of <tau>(Pe 13) and Pe(37 s)).  About 76 s on one core.
"""
from __future__ import annotations

import numpy as np

from . import dynamics, fits, geometry
from .dev.realisation import BURN_IN_S, D_C_MM, stays

READINGS = (
    ("slide_excess / excess", {"sliding": "slide_excess", "wall_rule": "excess"}),
    ("slide_excess / zero_normal / exact", {"sliding": "slide_excess", "wall_rule": "zero_normal",
                                            "corner_normal": "per_wall", "head_rule_realisation": "exact"}),
    ("slide_excess / zero_normal / single", {"sliding": "slide_excess", "wall_rule": "zero_normal",
                                             "corner_normal": "per_wall",
                                             "head_rule_realisation": "single_correction"}),
)
#: time steps (s): v_r dt from 0.012 to 0.46 l_r; 50/29 s is v_r dt = 0.2 l_r
DTS = (0.1, 0.25, 0.5, 1.0, 50.0 / 29.0, 2.0, 3.0, 4.0)
PES = (8.0, 13.0, 20.0, 30.0)
LEVEL_S = 37.0  # the experiment's <tau> (Sec. IV B)
SPLIT_S = 35.0  # Fig. 9(c, d)


def measure(rods: int = 32, duration: float = 20_000.0, resamples: int = 400, seed: int = 36) -> list[dict]:
    """One row per (reading, dt): Estimates of <tau>(Pe 13), tau_a, tau_b, Pe(37 s), and <tau> at every Pe."""
    chamber = geometry.square(40.0)
    rows = []
    for r, (label, rule) in enumerate(READINGS):
        for j, dt in enumerate(DTS):
            T = round((BURN_IN_S + duration) / dt) * dt
            means, reps, at13 = [], [], None
            for k, pe in enumerate(PES):
                m = dynamics.RodModel.from_peclet(pe).with_(dt=dt, **rule)
                rng = np.random.default_rng(np.random.SeedSequence([seed, 3, r, j, k]))
                run = dynamics.simulate_lanes(chamber, m, T, rng, rods, record_interval=dt)
                st = stays(chamber, run, rods, D_C_MM, BURN_IN_S)
                est, replicates = fits.survival.stay_mean_and_replicates(*st, unit="s", n_resamples=resamples)
                means.append(est.value)
                reps.append(replicates)
                if pe == 13.0:
                    at13 = (est, fits.split_exponential_censored(*st, split=SPLIT_S, step=dt, bin_width=5.0,
                                                                 n_resamples=resamples))
            cross = fits.level_crossing_estimate(np.array(PES), np.array(means), np.array(reps).T, LEVEL_S)
            est, sp = at13
            rows.append({"reading": label, "dt": dt, "tau13": est, "tau_a": sp["tau_a"], "tau_b": sp["tau_b"],
                         "pe37": cross, "means": means})
    return rows


def as_metrics(rows: list[dict]) -> dict:
    """Metric dicts (replicate.fits.metric) keyed '<quantity>[<reading>, dt=<dt>]'."""
    out = {}
    for r in rows:
        for q, what in (("tau13", "<tau> at Pe 13"), ("tau_a", "tau_a at Pe 13"), ("tau_b", "tau_b at Pe 13"),
                        ("pe37", "Pe at <tau> = 37 s")):
            key = f"{q}[{r['reading']}, dt={r['dt']:.6g}]"
            out[key] = fits.metric(r[q], f"{what}, {r['reading']}, dt {r['dt']:.4g} s")
    return out


def _inside(m: dict, lo: float, hi: float) -> bool:
    return m.get("ci_low") is not None and m.get("ci_high") is not None and lo <= m["ci_low"] and m["ci_high"] <= hi


def window(metrics: dict, bands: dict) -> dict:
    """Per reading, the dt at which both calibration claims are reproduced (the whole CI of <tau>(Pe 13)
    and of Pe(37 s) inside the paper's band; ``bands``: 'tau13' and 'pe37' -> (low, high))."""
    out = {}
    for label, _ in READINGS:
        out[label] = [dt for dt in DTS if all(
            _inside(metrics.get(f"{q}[{label}, dt={dt:.6g}]", {}), *bands[q]) for q in ("tau13", "pe37"))]
    return out
