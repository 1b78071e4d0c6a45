"""Running one simulation shard and reading/writing results atomically.

Every file is written to a temporary name in the same folder and moved into
place with ``os.replace`` only when complete, so an interrupted run never leaves
a file that a later run would trust (Snakemake also deletes the outputs of a
failed job).
"""
from __future__ import annotations

import json
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from . import dynamics, geometry
from .seeds import shard_seed

#: Progress is logged after each of this many chunks of a shard.
N_CHUNKS = 10


def _atomic(path: Path, writer) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    os.close(fd)
    try:
        writer(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_npz(path, **arrays) -> None:
    def w(tmp):
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)

    _atomic(Path(path), w)


def save_json(path, obj) -> None:
    def w(tmp):
        with open(tmp, "w") as fh:
            json.dump(obj, fh, indent=2, sort_keys=False, default=_jsonable)
            fh.write("\n")

    _atomic(Path(path), w)


def save_text(path, text: str) -> None:
    def w(tmp):
        with open(tmp, "w") as fh:
            fh.write(text)

    _atomic(Path(path), w)


def _jsonable(x):
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.floating,)):
        return float(x)
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(f"not JSON serialisable: {type(x).__name__}")


def load_npz(path) -> dict:
    with np.load(path, allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


def model_from_spec(spec: dict) -> dynamics.RodModel:
    return dynamics.RodModel(**spec["model"])


def run_shard(spec: dict, shard: int, out_path, log=print) -> dict:
    """Simulate shard ``shard`` of experiment ``spec`` and write its frames to ``out_path`` (.npz).

    The shard runs in N_CHUNKS consecutive pieces from one Generator (identical to
    one piece: the kernel continues the same stream and state), logging percent done
    and steps per second after each.
    """
    chamber = geometry.from_spec(spec["chamber"])
    model = model_from_spec(spec)
    ss = shard_seed(spec, shard)
    rng = np.random.default_rng(ss)
    total = spec["shard_duration_s"]
    rec = spec["record_interval_s"]
    n_rec = int(round(total / rec))
    bounds = np.linspace(0, n_rec, N_CHUNKS + 1).round().astype(int)
    state = None
    parts = []
    counters = {}
    t_wall = time.perf_counter()
    steps_done = 0
    for i in range(N_CHUNKS):
        n = int(bounds[i + 1] - bounds[i])
        if n == 0:
            continue
        t0 = time.perf_counter()
        tr = dynamics.simulate(chamber, model, n * rec, rng, record_interval=rec, initial=state)
        el = time.perf_counter() - t0
        state = tr.final_state
        sl = slice(None) if not parts else slice(1, None)
        parts.append(np.column_stack([tr.centre[sl], tr.theta[sl], tr.length[sl], tr.contact_steps[sl]]))
        for k, v in tr.counters.items():
            counters[k] = counters.get(k, 0) + v
        steps_done += tr.counters["steps"]
        log(f"{spec['name']} shard {shard}: {100 * bounds[i + 1] / n_rec:5.1f} % done, {tr.counters['steps'] / max(el, 1e-9):.3e} steps/s")
    frames = np.concatenate(parts)
    wall = time.perf_counter() - t_wall
    meta = {
        "experiment": spec["name"],
        "shard": shard,
        "seed_entropy": int(ss.entropy),
        "seed_spawn_key": list(ss.spawn_key),
        "spec": spec,
        "counters": counters,
        "wall_s": wall,
        "steps_per_s": steps_done / max(wall, 1e-9),
    }
    save_npz(
        out_path,
        t=np.arange(len(frames)) * rec,
        centre=frames[:, :2],
        theta=frames[:, 2],
        length=frames[:, 3],
        contact_steps=frames[:, 4].astype(np.int64),
        meta=np.array(json.dumps(meta)),
    )
    log(f"{spec['name']} shard {shard}: done in {wall:.2f} s, counters {counters}")
    return meta


def shard_meta(data: dict) -> dict:
    return json.loads(str(data["meta"]))
