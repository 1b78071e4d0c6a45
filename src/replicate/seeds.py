"""Random streams: one root SeedSequence, one child per (experiment, shard).

Shard k of experiment E draws from ``SeedSequence(seed, spawn_key=(crc32(E), k))``:
a child of the root ``SeedSequence(seed)`` keyed by the experiment's name, so a
run is reproducible from the config alone, independent of ``--cores``, of the
order in which experiments are listed and of which other experiments exist.
"""
from __future__ import annotations

import zlib

import numpy as np


def shard_seed(spec: dict, shard: int) -> np.random.SeedSequence:
    """SeedSequence of shard ``shard`` of the experiment ``spec`` (needs ``spec["seed"]``, ``spec["name"]``)."""
    return np.random.SeedSequence(spec["seed"], spawn_key=(zlib.crc32(spec["name"].encode()), int(shard)))


#: Seeds of the figures' own resampling and subsampling (bootstrap, mixture refits, the points a
#: scatter plot shows), by what they seed.  A figure takes its seeds from here and nowhere else;
#: where it needs several streams of one kind it adds the index of the run (``analysis_seed``).
#: The corner-stay statistics (<tau>, tau_a, tau_b) are seeded by their stays instead
#: (replicate.fits.survival.data_seed), so that one run's stays get one interval in every figure.
ANALYSIS_SEEDS = {
    "fig3b.scatter": 0,
    "fig3cd.scatter": 1,
    "fig4d.kernel": 0,          # the noise-free kernel draws nothing, but takes a Generator
    "corner_angle.psi": 20,       # + index of the run; +100 for the sd
    "corner_angle.exit": 40,      # + index of the angle; +100 for the default-D_t starts
    "corner_angle.apex_psi": 5200,        # + index of the apex-hexagon run; +100 for the sd
    "corner_angle.width": 5400,           # + index of the Pe: draws for the step's width
    "corner_angle.vertex_heading": 5500,  # + index of the angle; +100 for the default-D_t starts
    "corner_angle.explained": 6000,       # + 100 x index of the Pe + the angle (deg)
    "fig9.scatter": 2,
    "fig9.mixture": 3,
    "fig9.rigid": 7,            # the psi_c mean; +100 for the psi_c sd
    "fig9.fluct": 8,
    "fig9.long_mean": 11,
    "fig9.long_sd": 12,
    "fig9.entry": 13,          # bootstrap of the entry-angle correlation (Fig. 9(e))
    "fig9.bisector": 14,       # short stays' density at pi/4 (Fig. 9(f))
    "fig9.entry_bisector": 15,  # short stays' entry angle at pi/4 (Fig. 9(f) read otherwise)
    "fig9.long_tau": 16,       # the mean of the stays >= the split (tau_b read otherwise)
}


def analysis_seed(name: str, index: int = 0) -> int:
    """Seed ``name`` of :data:`ANALYSIS_SEEDS`, offset by ``index``."""
    return ANALYSIS_SEEDS[name] + int(index)
