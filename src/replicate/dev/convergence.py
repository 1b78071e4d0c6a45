"""Convergence of <tau> in the time step: ``python -m replicate.dev.convergence [--seeds 5]``.

Runs the square_pe13 and square_pe13_dl experiments of config.yaml (their layout: rods x duration,
burn-in) at dt = 0.01, 0.005, 0.0025, 0.00125 s, each with ``--seeds`` independent random streams
(the run's name, which keys its SeedSequence, gets the seed's index), analyses them with the
config's analysis section and prints <tau> per run, the mean over seeds with its se, and a
weighted fit <tau> = a + b sqrt(dt) (the order-1/2 convergence of an Euler scheme with a boundary
rule) extrapolated to dt -> 0.  The numbers quoted at ``model.dt_s`` in config.yaml come from here.
About 2 minutes on one core with 5 seeds.
"""
from __future__ import annotations

import argparse
import copy
import tempfile

import numpy as np
import yaml

from .. import analysis, checker, config, plan, shards, simio
from ..runspec import RunSpec

DTS = (0.01, 0.005, 0.0025, 0.00125)


def measure(seeds: int = 5, experiments=("square_pe13", "square_pe13_dl")) -> dict:
    cfg = checker.load(yaml.safe_load((config.ROOT / "config.yaml").read_text()))
    runs = plan.plan(cfg).experiments
    out: dict = {}
    for exp in experiments:
        for dt in DTS:
            for k in range(seeds):
                spec = copy.deepcopy(runs[exp])
                spec["model"]["dt"] = dt
                spec["name"] = f"dtcheck_{exp}_{k}"
                with tempfile.TemporaryDirectory() as d:
                    shards.run_shard(RunSpec.from_dict(spec), 0, f"{d}/s.npz", log=lambda m: None)
                    a = analysis.analyse_experiment(spec, [simio.load_npz(f"{d}/s.npz")], cfg["analysis"])
                tau = a["stay_tau"]
                out.setdefault(exp, {}).setdefault(dt, []).append(
                    (float(tau.mean()), float(tau.std(ddof=1) / np.sqrt(len(tau))), len(tau))
                )
    return out


def extrapolate(by_dt: dict) -> dict:
    dts = np.array(sorted(by_dt))
    m = np.array([np.mean([r[0] for r in by_dt[d]]) for d in dts])
    se = np.array([np.sqrt(sum(r[1] ** 2 for r in by_dt[d])) / len(by_dt[d]) for d in dts])
    A = np.vstack([np.ones_like(dts), np.sqrt(dts)]).T
    w = 1 / se**2
    cov = np.linalg.inv((A * w[:, None]).T @ A)
    coef = cov @ (A * w[:, None]).T @ m
    return {
        "dt": dts,
        "mean": m,
        "se": se,
        "a": coef[0],
        "a_se": float(np.sqrt(cov[0, 0])),
        "b": coef[1],
        "b_se": float(np.sqrt(cov[1, 1])),
    }


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=5)
    args = ap.parse_args(argv)
    for exp, by in measure(args.seeds).items():
        e = extrapolate(by)
        for d, m, s in zip(e["dt"], e["mean"], e["se"]):
            print(
                f"{exp}  dt = {d:<8g} <tau> = {m:.3f} +- {s:.3f} s  (runs: {', '.join(f'{r[0]:.2f}' for r in by[d])})"
            )
        print(
            f"{exp}  <tau> = a + b sqrt(dt): a = {e['a']:.3f} +- {e['a_se']:.3f} s (dt -> 0), "
            f"b = {e['b']:.2f} +- {e['b_se']:.2f}"
        )


if __name__ == "__main__":
    main()
