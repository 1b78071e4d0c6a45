"""The coarse-step family against the time step (issue 36, item 3, as a measurement):
``python -m replicate.dev.dt_scan [--rods 32] [--duration 20000]``.

For three fixed readings -- slide_excess / excess (the search's example coarse reading; its two
realisations take the same steps, replicate.dev.realisation), and slide_excess / zero_normal
(per_wall) under each realisation -- <tau> at Pe 8, 13, 20 and 30 in the 40 mm square, sampled every
step, any exit ending a stay, d_c 3 mm, at dt = 0.1 ... 4 s.  Prints per (reading, dt): <tau>(Pe 13)
with its rod-bootstrap se, tau_a and tau_b of Pe 13's stays (replicate.fits.split_exponential_censored,
split 35 s), and the Pe at which <tau> reaches 37 s (linear interpolation in the four Pe; CI from the
rod-resampled replicates, replicate.fits.level_crossing_estimate).  The choices are fixed here, before
the numbers: no search.  Each (reading, dt, Pe) has its own SeedSequence.  A few minutes on one core.
"""
from __future__ import annotations

import argparse

import numpy as np

from .. import dynamics, fits, geometry
from .realisation import BURN_IN_S, D_C_MM, stays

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


def measure(rods: int = 32, duration: float = 20_000.0, resamples: int = 400) -> list[dict]:
    chamber = geometry.square(40.0)
    rows = []
    for r, (label, rule) in enumerate(READINGS):
        for j, dt in enumerate(DTS):
            T = round((BURN_IN_S + duration) / dt) * dt
            means, reps, at13 = [], [], None
            for k, pe in enumerate(PES):
                m = dynamics.RodModel.from_peclet(pe).with_(dt=dt, **rule)
                rng = np.random.default_rng(np.random.SeedSequence([36, 3, r, j, k]))
                run = dynamics.simulate_lanes(chamber, m, T, rng, rods, record_interval=dt)
                st = stays(chamber, run, rods, D_C_MM, BURN_IN_S)
                est = fits.stay_mean(*st, unit="s", n_resamples=resamples)
                means.append(est.value)
                reps.append(fits.survival.stay_mean_replicates(*st, n_resamples=resamples))
                if pe == 13.0:
                    at13 = (est, fits.split_exponential_censored(*st, SPLIT_S, dt, 5.0, resamples))
            cross = fits.level_crossing_estimate(np.array(PES), np.array(means), np.array(reps).T, LEVEL_S)
            est, sp = at13
            rows.append({"reading": label, "dt": dt, "tau13": est, "tau_a": sp["tau_a"], "tau_b": sp["tau_b"],
                         "pe37": cross, "means": means})
    return rows


def _ci(e) -> str:
    if e.value != e.value:
        return "n/a"
    return f"{e.value:.3g} [{e.ci_low:.3g}, {e.ci_high:.3g}]"


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rods", type=int, default=32)
    ap.add_argument("--duration", type=float, default=20_000.0)
    a = ap.parse_args(argv)
    print(f"40 mm square, every step sampled, any exit, d_c {D_C_MM:g} mm, {a.rods} rods x {a.duration:g} s after "
          f"{BURN_IN_S:g} s per (reading, dt, Pe); Pe {', '.join(f'{p:g}' for p in PES)}")
    print("| reading | dt (s) | v_r dt / l_r | <tau>(Pe 13) (s) | tau_a (s) | tau_b (s) | Pe at 37 s | "
          "<tau> at Pe 8, 13, 20, 30 (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for r in measure(a.rods, a.duration):
        print(f"| {r['reading']} | {r['dt']:.3g} | {1.74 * r['dt'] / 15.0:.3g} | {_ci(r['tau13'])} | "
              f"{_ci(r['tau_a'])} | {_ci(r['tau_b'])} | {_ci(r['pe37'])} | "
              f"{', '.join(f'{v:.3g}' for v in r['means'])} |")


if __name__ == "__main__":
    main()
