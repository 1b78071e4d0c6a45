"""The coarse-step family against the time step, printed as a table:
``python -m replicate.dev.dt_scan [--rods 32] [--duration 20000]``; the measurement is
replicate.coarse_step's (the workflow's target ``coarse_step``).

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

from ..coarse_step import DTS, PES, READINGS, measure  # noqa: F401  (the workflow's target coarse_step)
from .realisation import BURN_IN_S, D_C_MM


def _ci(e) -> str:
    if e.value != e.value:
        return "n/a"
    return f"{e.value:.3g} [{e.ci_low:.3g}, {e.ci_high:.3g}]"


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rods", type=int, default=32)
    ap.add_argument("--duration", type=float, default=20_000.0)
    a = ap.parse_args(argv)
    print(f"40 mm square, every step sampled, any exit, d_c {D_C_MM:g} mm, "
          f"{a.rods} rods x {a.duration:g} s after {BURN_IN_S:g} s per (reading, dt, Pe); "
          f"Pe {', '.join(f'{p:g}' for p in PES)}")
    print("| reading | dt (s) | v_r dt / l_r | <tau>(Pe 13) (s) | tau_a (s) | tau_b (s) | Pe at 37 s | "
          "<tau> at Pe 8, 13, 20, 30 (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for r in measure(a.rods, a.duration):
        print(f"| {r['reading']} | {r['dt']:.3g} | {1.74 * r['dt'] / 15.0:.3g} | {_ci(r['tau13'])} | "
              f"{_ci(r['tau_a'])} | {_ci(r['tau_b'])} | {_ci(r['pe37'])} | "
              f"{', '.join(f'{v:.3g}' for v in r['means'])} |")


if __name__ == "__main__":
    main()
