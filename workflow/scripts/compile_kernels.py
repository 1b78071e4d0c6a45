"""Compile (or load from numba's cache) every kernel once, before the simulation jobs start in parallel."""
import time

import numpy as np

from replicate import dynamics, geometry, kernel_cache

t0 = time.perf_counter()
lines = []


def compile_all():
    for ch in (geometry.square(40.0), geometry.circle(20.0), geometry.l_shape(40.0)):
        for D_l in (0.0, 3.6):
            dynamics.simulate(ch, dynamics.RodModel(D_l=D_l), 1.0, np.random.default_rng(0))


kernel_cache.call(compile_all, log=lambda m: (print(m), lines.append(m)))  # a damaged cache: emptied, compiled again
with open(snakemake.log[0], "w") as fh:
    print("\n".join(lines + [f"kernels ready in {time.perf_counter() - t0:.2f} s"]), file=fh)
