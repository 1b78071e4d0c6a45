"""The head rule's two realisations at a coarse step:
``python -m replicate.dev.realisation [--rods 64] [--duration 50000]``.

<tau> at Pe 13 in the 40 mm square at dt = 0.2 l_r / v_r = 50/29 s, sampled every step, any exit
ending a stay, d_c = 3 mm, for slide_all / slide_excess x excess / zero_normal-per_wall, under both
realisations of the correction (model.head_rule_realisation).  Each (rule, realisation) is ``--rods``
rods of ``--duration`` s after a 200 s burn-in, from one SeedSequence per rule (the same draws for the
two realisations, so their difference is paired).  Prints one line per run: <tau> with its rod-bootstrap
se (replicate.fits.stay_mean, censored stays kept), the number of stays, and the kernel's counters.
A measurement for the closing note and docs/model.md, not a workflow target: about 10 s on one core.
"""
from __future__ import annotations

import argparse

import numpy as np

from .. import dynamics, fits, geometry
from ..events import lane_stays as stays

RULES = (
    ("slide_all", "excess", "vertex"),
    ("slide_excess", "excess", "vertex"),
    ("slide_all", "zero_normal", "per_wall"),
    ("slide_excess", "zero_normal", "per_wall"),
)
REALISATIONS = ("exact", "single_correction")
DT = 50.0 / 29.0  # v_r dt = 0.2 l_r at v_r = 1.74 mm/s, l_r = 15 mm
BURN_IN_S = 200.0
D_C_MM = 3.0


def measure(rods: int = 64, duration: float = 50_000.0, Pe: float = 13.0, dt: float = DT) -> list[dict]:
    chamber = geometry.square(40.0)
    T = BURN_IN_S + duration
    T = round(T / dt) * dt
    rows = []
    for k, (sliding, wall, corner) in enumerate(RULES):
        for real in REALISATIONS:
            m = dynamics.RodModel.from_peclet(Pe).with_(dt=dt, sliding=sliding, wall_rule=wall, corner_normal=corner,
                                                         head_rule_realisation=real)
            rng = np.random.default_rng(np.random.SeedSequence([36, k]))
            run = dynamics.simulate_lanes(chamber, m, T, rng, rods, record_interval=dt)
            est = fits.stay_mean(*stays(chamber, run, rods, D_C_MM, BURN_IN_S), unit="s", n_resamples=1000)
            rows.append({"sliding": sliding, "wall_rule": wall, "corner_normal": corner, "realisation": real,
                         "mean_tau": est.value, "se": est.se, "ci": (est.ci_low, est.ci_high), "n": est.n,
                         "n_of": est.n_of, "counters": run.counter_totals()})
    return rows


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rods", type=int, default=64)
    ap.add_argument("--duration", type=float, default=50_000.0)
    a = ap.parse_args(argv)
    print(f"dt = {DT:.6g} s (v_r dt = {1.74 * DT / 15.0:.3g} l_r), Pe 13, 40 mm square, every step sampled, "
          f"any exit, d_c {D_C_MM:g} mm, {a.rods} rods x {a.duration:g} s after {BURN_IN_S:g} s")
    print("| sliding | wall rule | realisation | <tau> (s) | se (s) | 95 % CI (s) | stays |")
    print("|---|---|---|---|---|---|---|")
    for r in measure(a.rods, a.duration):
        wall = r["wall_rule"] + ("/" + r["corner_normal"] if r["wall_rule"] == "zero_normal" else "")
        print(f"| {r['sliding']} | {wall} | {r['realisation']} | {r['mean_tau']:.2f} | {r['se']:.2f} | "
              f"[{r['ci'][0]:.2f}, {r['ci'][1]:.2f}] | {r['n']} ({r['n_of']}) |")


if __name__ == "__main__":
    main()
