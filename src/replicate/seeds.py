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
