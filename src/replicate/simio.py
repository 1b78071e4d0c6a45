"""Running one simulation shard and reading/writing results atomically.

Every file is written to a temporary name in the same folder and moved into
place with ``os.replace`` only when complete, so an interrupted run never leaves
a file that a later run would trust (Snakemake also deletes the outputs of a
failed job).
"""
from __future__ import annotations

import glob
import json
import os
import tempfile
import time
import zipfile
import zlib
from pathlib import Path

import numpy as np

from . import dynamics, geometry
from .seeds import shard_seed

#: Seconds of wall time between two progress lines in a shard's log (and one at the end).
PROGRESS_EVERY_S = 10.0


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: Mode of every output: what an ordinary open() would give under the process's umask (mkstemp's
#: temporary files are 0600, which would leave results unreadable to collaborators).
FILE_MODE = 0o666 & ~_umask()


#: Temporary files of :func:`atomic_write`: ``.{name}.{random}.part`` next to the output.
PART_GLOB = ".*.part"


def remove_stale_parts(root) -> list[Path]:
    """Remove every temporary file a killed writer left under ``root`` (SIGKILL runs no cleanup).

    Called by the workflow's ``onstart`` hook, i.e. with Snakemake's lock on the directory held
    and before any job of the run starts, so no live writer of this workflow owns such a file.
    """
    gone = []
    for f in Path(root).rglob(PART_GLOB):
        if f.is_file():
            f.unlink(missing_ok=True)
            gone.append(f)
    return gone


def atomic_write(path, writer) -> None:
    """Write ``path`` through ``writer(tmp)`` into a temporary file, then rename it into place.

    A reader never sees a half-written output.  Leftovers of an earlier, killed write of the same
    path are removed first (a path has one writer at a time: one job per output, and Snakemake's
    lock keeps a second workflow process out of the directory).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    for old in path.parent.glob(f".{glob.escape(path.name)}.*.part"):
        old.unlink(missing_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    os.close(fd)
    try:
        writer(tmp)
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_npz(path, **arrays) -> None:
    def w(tmp):
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)

    atomic_write(path, w)


def save_json(path, obj) -> None:
    def w(tmp):
        with open(tmp, "w") as fh:
            json.dump(obj, fh, indent=2, sort_keys=False, default=_jsonable)
            fh.write("\n")

    atomic_write(path, w)


def save_text(path, text: str) -> None:
    def w(tmp):
        with open(tmp, "w") as fh:
            fh.write(text)

    atomic_write(path, w)


def _jsonable(x):
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.floating,)):
        return float(x)
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(f"not JSON serialisable: {type(x).__name__}")


class DamagedFile(ValueError):
    """A result file that cannot be read back whole (truncated, corrupted)."""


def load_npz(path) -> dict:
    """All arrays of an .npz file, every member's CRC-32 checked (zipfile does it as it reads).

    A file that cannot be read whole is removed, so that the next run rebuilds it, and
    ``DamagedFile`` names it.
    """
    try:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    except (zipfile.BadZipFile, EOFError, ValueError, OSError, zlib.error) as e:
        if isinstance(e, FileNotFoundError):
            raise
        try:
            os.unlink(path)
        except OSError:
            pass
        raise DamagedFile(f"{path}: damaged ({type(e).__name__}: {e}); removed: run the workflow again to rebuild it") from None


#: Arrays every shard file holds (see run_shard).
SHARD_ARRAYS = ("t", "centre", "theta", "length", "contact_steps", "meta")


def shard_damage(path) -> str | None:
    """Why the shard file at ``path`` cannot be trusted, or None; cheap (reads the zip directory only).

    Catches truncation and missing arrays (the zip directory sits at the file's end, and every
    member must lie inside the file); corruption inside a member is caught by its CRC-32 when
    the file is read (``load_npz``).
    """
    try:
        size = os.path.getsize(path)
        with zipfile.ZipFile(path) as z:
            infos = {i.filename: i for i in z.infolist()}
    except (zipfile.BadZipFile, OSError, ValueError) as e:
        return f"{type(e).__name__}: {e}"
    missing = [a for a in SHARD_ARRAYS if f"{a}.npy" not in infos]
    if missing:
        return f"arrays missing: {missing}"
    for info in infos.values():
        if info.header_offset + info.compress_size > size:
            return f"member {info.filename} runs past the end of the file ({size} bytes)"
    return None


def model_from_spec(spec: dict) -> dynamics.RodModel:
    return dynamics.RodModel(**spec["model"])


def write_spec(spec: dict, shard_path) -> None:
    """The run's spec as ``spec.json`` beside its shard ``shard_path`` (results/sim/<key>/): what
    the cache key stands for, readable.  Written once per key (the same content from every shard)."""
    path = Path(shard_path).parent / "spec.json"
    text = json.dumps(spec, indent=1, sort_keys=True) + "\n"
    if path.is_file() and path.read_text() == text:
        return
    # shards of one run may write it at once: each through a temporary file of its own, renamed into
    # place (not atomic_write, which removes the temporary files of other writers of the same path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".spec.json.", suffix=".part")
    with os.fdopen(fd, "w") as fh:
        fh.write(text)
    os.chmod(tmp, FILE_MODE)
    os.replace(tmp, path)


def run_shard(spec: dict, shard: int, out_path, log=print) -> dict:
    """Simulate shard ``shard`` of experiment ``spec`` and write its frames to ``out_path`` (.npz).

    A shard is ``spec["lanes"]`` independent rods (lanes) advanced together by the lane
    kernel from one Generator, each for ``shard_duration_s`` (burn-in included); each
    rod is one statistical unit of the analysis.  Progress (rod-seconds done, rate and
    an estimate of the time left) goes to ``log`` every PROGRESS_EVERY_S seconds of wall
    time; how the run is cut into kernel calls does not change its numbers.

    File: t (F,), centre (F, L, 2), theta (F, L), length (F, L), contact_steps (F, L)
    and ``meta`` (JSON: seed, spec, counters per lane and in total, timing).
    """
    chamber = geometry.from_spec(spec["chamber"])
    model = model_from_spec(spec)
    ss = shard_seed(spec, shard)
    rng = np.random.default_rng(ss)
    lanes = int(spec.get("lanes", 1))
    total = spec["shard_duration_s"]
    rec = spec["record_interval_s"]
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
        log(f"{spec['name']} shard {shard}: {rod_s:.4g} of {rod_s_total:.4g} rod-s ({100 * done / max(steps_total, 1):5.1f} %), "
            f"{rate:.4g} rod-s/s ({done / el:.3e} steps/s), about {left:.0f} s left")

    initial = dynamics.start_states(chamber, model, spec.get("start"), lanes)
    run = dynamics.simulate_lanes(chamber, model, total, rng, lanes, record_interval=rec, initial=initial, progress=progress)
    wall = time.perf_counter() - t_wall
    counters = run.counter_totals()
    meta = {
        "experiment": spec["name"],
        "shard": shard,
        "lanes": lanes,
        "seed_entropy": int(ss.entropy),
        "seed_spawn_key": list(ss.spawn_key),
        "spec": spec,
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
    log(f"{spec['name']} shard {shard}: done in {wall:.2f} s, {lanes} lanes, counters {counters}")
    return meta


def rods(data: dict) -> list[dict]:
    """The rods (lanes) of one loaded shard file, each as a dict of 1-D frame arrays (t, centre, theta, length, contact_steps)."""
    th = data["theta"]
    if th.ndim == 1:  # a one-rod record
        return [data]
    return [{"t": data["t"], "centre": data["centre"][:, i], "theta": th[:, i], "length": data["length"][:, i],
             "contact_steps": data["contact_steps"][:, i]} for i in range(th.shape[1])]


def shard_meta(data: dict) -> dict:
    return json.loads(str(data["meta"]))
