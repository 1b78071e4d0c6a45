"""The coarse-step family against the time step, printed as a table:
``python -m replicate.dev.dt_scan [--rods 32] [--duration 20000]``; the measurement is
replicate.coarse_step's (the workflow's target ``coarse_step``), with config.yaml's design.

For the scan's three fixed readings (replicate.coarse_step.READINGS), <tau> at each Pe of ``coarse_step.Pe``
in its chamber, sampled every step and every ~fixed interval, any exit ending a stay, at each of its time
steps.  Prints per (reading, sampling, dt): <tau>(Pe_main) with its rod-bootstrap CI, tau_a and tau_b of
Pe_main's stays, and the Pe at which <tau> reaches the level (CI from the rod-resampled replicates).  The
choices are fixed in config.yaml, before the numbers: no search.  A few minutes on one core at small sizes.
"""
from __future__ import annotations

import argparse
from dataclasses import replace

import yaml

from .. import checker
from ..coarse_step import READINGS, Scan, measure  # noqa: F401  (the workflow's target coarse_step)
from ..provenance import ROOT


def _ci(e) -> str:
    if e.value != e.value:
        return "n/a"
    return f"{e.value:.3g} [{e.ci_low:.3g}, {e.ci_high:.3g}]"


def scan_of(rods: int, duration: float, resamples: int | None = None) -> Scan:
    """config.yaml's scan with ``rods`` rods of ``duration`` s (and ``resamples``, where given)."""
    scan = Scan.from_config(checker.load(yaml.safe_load((ROOT / "config.yaml").read_text())))
    return replace(scan, rods=rods, duration=duration, **({"resamples": resamples} if resamples else {}))


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rods", type=int, default=32)
    ap.add_argument("--duration", type=float, default=20_000.0)
    a = ap.parse_args(argv)
    scan = scan_of(a.rods, a.duration)
    print(f"chamber {scan.chamber}, any exit, d_c {scan.d_c:g} mm, {scan.rods} rods x {scan.duration:g} s after "
          f"{scan.burn_in:g} s per (reading, dt, Pe); Pe {', '.join(f'{p:g}' for p in scan.pes)}")
    print(f"| reading | dt (s) | v_r dt / l_r | <tau>(Pe {scan.pe_main:g}) (s) | tau_a (s) | tau_b (s) | "
          f"Pe at {scan.level_s:g} s | <tau> at each Pe (s) |")
    print("|---|---|---|---|---|---|---|---|")
    v_r, l_r = scan.model["v_r_mm_s"], scan.model["l_r_mm"]
    for r in measure(scan):
        print(f"| {r['reading']} | {r['dt']:.3g} | {v_r * r['dt'] / l_r:.3g} | {_ci(r['tau13'])} | "
              f"{_ci(r['tau_a'])} | {_ci(r['tau_b'])} | {_ci(r['pe37'])} | "
              f"{', '.join(f'{v:.3g}' for v in r['means'])} |")


if __name__ == "__main__":
    main()
