"""Running one simulation shard: the kernel on one random stream, its frames written atomically.

Kept apart from the file I/O (replicate.simio), so that a rule that only reads and writes files
(a plot, a fit) does not depend on the kernel's source (replicate.workflow_plan derives rule
inputs from imports).
"""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from . import dynamics, geometry, kernel_cache, lifeline, runspec, simio
from .seeds import shard_seed
from .simio import save_npz

#: Seconds of wall time between two progress lines in a shard's log (and one at the end).
PROGRESS_EVERY_S = 10.0


def model_from_spec(spec: runspec.RunSpec) -> dynamics.RodModel:
    return dynamics.RodModel(**spec.model)


def write_spec(spec: runspec.RunSpec, shard_path) -> None:
    """The run's spec as ``spec.json`` beside its shard ``shard_path``: what its shards depend on
    (:meth:`replicate.runspec.RunSpec.simulated`; :func:`replicate.simio.write_spec` writes it)."""
    simio.write_spec(spec.simulated(), Path(shard_path).parent)


def run_shard(spec: runspec.RunSpec, shard: int, out_path, log=print) -> dict:
    """Simulate shard ``shard`` of the run ``spec`` and write its frames to ``out_path`` (.npz).

    A shard is ``spec.lanes`` independent rods (lanes) advanced together by the lane kernel from
    one Generator, each for ``spec.shard_duration_s`` (burn-in included); each rod is one
    statistical unit of the analysis.  Progress (rod-seconds done, rate and an estimate of the
    time left) goes to ``log`` every PROGRESS_EVERY_S seconds of wall time; how the run is cut into
    kernel calls does not change its numbers.  A spec dict (a job's params, ``spec.json``) is
    read with :meth:`replicate.runspec.RunSpec.from_dict` first.

    File: t (F,), centre (F, L, 2), theta (F, L), length (F, L), contact_steps (F, L)
    and ``meta`` (JSON: seed, spec (:meth:`~replicate.runspec.RunSpec.as_dict`), counters per lane
    and in total, timing).
    """
    if not isinstance(spec, runspec.RunSpec):
        raise TypeError(f"run_shard takes a RunSpec (RunSpec.from_dict reads a spec dict), not {type(spec).__name__}")
    d = spec.as_dict()
    if lifeline.hold():  # a job of a killed Snakemake run is killed too, not left to write later
        log(f"{spec.name} shard {shard}: dies with Snakemake process {lifeline.holder()} (replicate.lifeline)")
    chamber = geometry.from_spec(spec.chamber)
    model = model_from_spec(spec)
    ss = shard_seed(d, shard)
    lanes = int(spec.lanes)
    total = spec.shard_duration_s
    rec = spec.record_interval_s
    rod_s_total = lanes * total
    t_wall = time.perf_counter()
    last = [t_wall]

    def progress(done, steps_total):
        now = time.perf_counter()
        if now - last[0] < PROGRESS_EVERY_S and done < steps_total:
            return
        last[0] = now
        el = max(now - t_wall, 1e-9)
        rod_s = rod_s_total * done / max(steps_total, 1)
        rate = rod_s / el
        left = (rod_s_total - rod_s) / rate if rate > 0 else float("nan")
        log(
            f"{spec.name} shard {shard}: {rod_s:.4g} of {rod_s_total:.4g} rod-s "
            f"({100 * done / max(steps_total, 1):5.1f} %), "
            f"{rate:.4g} rod-s/s ({done / el:.3e} steps/s), about {left:.0f} s left"
        )

    def simulate():
        initial = dynamics.start_states(chamber, model, spec.start, lanes)
        return dynamics.simulate_lanes(
            chamber,
            model,
            total,
            np.random.default_rng(ss),
            lanes,
            record_interval=rec,
            initial=initial,
            progress=progress,
        )

    # a damaged numba cache is emptied and the kernels compiled again (kernel_cache); the stream is
    # fresh for the second call (the failure comes from loading a kernel, before any draw)
    run = kernel_cache.call(simulate, log=log)
    wall = time.perf_counter() - t_wall
    counters = run.counter_totals()
    meta = {
        "experiment": spec.name,
        "shard": shard,
        "lanes": lanes,
        "seed_entropy": int(ss.entropy),
        "seed_spawn_key": list(ss.spawn_key),
        "spec": d,
        "counters": counters,
        "lane_counters": {k: run.counters[:, j].tolist() for j, k in enumerate(run.COUNTER_NAMES)},
        "wall_s": wall,
        "steps_per_s": counters["steps"] / max(wall, 1e-9),
    }
    f = run.frames
    save_npz(
        out_path,
        t=run.t,
        centre=f[:, :, :2],
        theta=f[:, :, 2],
        length=f[:, :, 3],
        contact_steps=f[:, :, 4].astype(np.int32),
        meta=np.array(json.dumps(meta)),
    )
    log(f"{spec.name} shard {shard}: done in {wall:.2f} s, {lanes} lanes, counters {counters}")
    return meta
