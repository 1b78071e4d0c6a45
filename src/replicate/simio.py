"""Reading and writing results atomically (running a shard: replicate.shards).

Every file is written to a temporary name in the same folder and moved into
place with ``os.replace`` only when complete, so an interrupted run never leaves
a file that a later run would trust (Snakemake also deletes the outputs of a
failed job).
"""
from __future__ import annotations

import errno
import glob
import json
import os
import re
import shutil
import tempfile
import zipfile
import zlib
from pathlib import Path

import numpy as np

from . import lifeline
from .base import differences
from .scenarios import sim_spec


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: Mode of every output: what an ordinary open() would give under the process's umask (mkstemp's
#: temporary files are 0600, which would leave results unreadable to collaborators).
FILE_MODE = 0o666 & ~_umask()


#: Temporary files of :func:`atomic_write`: ``.{name}.{random}.part`` next to the output.
PART_GLOB = ".*.part"


def writer_tag() -> str:
    """This process as the writer of a temporary file: ``w<pid>s<start time>`` (the start time tells a
    reused PID from the writer), so that a concurrent run can tell a live writer's file from a dead one's."""
    st = lifeline.proc_stat(os.getpid())
    return f"w{os.getpid()}s{st[1] if st else 0}"


_TAG = re.compile(r"\.w(\d+)s(\d+)\.")


def _writer_alive(name: str) -> bool:
    m = _TAG.search(name)
    if m is None:
        return False  # written by older code, or not ours: no live writer can be named
    st = lifeline.proc_stat(int(m.group(1)))
    return st is not None and (int(m.group(2)) == 0 or st[1] == int(m.group(2)))


def spec_text(spec: dict) -> str:
    """A run's spec as its ``spec.json`` holds it."""
    return json.dumps(spec, indent=1, sort_keys=True) + "\n"


def write_spec(spec: dict, folder) -> bool:
    """The run's spec as ``spec.json`` in its shards' folder (results/sim/<key>/): what the cache key
    stands for, readable.  Written once per key (the same content from every shard); False where the
    file already says it.  Shards of one run may write it at once: each through a temporary file of its
    own, renamed into place (not :func:`atomic_write`, which removes the temporary files of other
    writers of the same path)."""
    path = Path(folder) / "spec.json"
    text = spec_text(spec)
    if path.is_file() and path.read_text() == text:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".spec.json.{writer_tag()}.", suffix=".part")
    with os.fdopen(fd, "w") as fh:
        fh.write(text)
    os.chmod(tmp, FILE_MODE)
    if not lifeline.alive():
        os.unlink(tmp)
        raise lifeline.Orphaned(f"{path}: not moved into place, the Snakemake run that started this job is gone")
    os.replace(tmp, path)
    return True


def refresh_spec_records(specs: dict, sim_dir) -> list[Path]:
    """Every ``spec.json`` under ``sim_dir`` whose key (its folder) is in ``specs`` (key -> the spec the
    key stands for) and that says something else, rewritten from ``specs``; the paths rewritten.  The
    file is the cache's readable record, never read back by the workflow (a shard's own meta is checked,
    :func:`spec_mismatch`), so an edited or damaged one would lie to a reader without this."""
    fixed = []
    for key, spec in specs.items():
        path = Path(sim_dir) / key / "spec.json"
        try:
            same = path.read_text() == spec_text(spec)
        except (OSError, UnicodeDecodeError):
            same = not path.exists()
        if not same and write_spec(spec, path.parent):
            fixed.append(path)
    return fixed


def remove_stale_parts(root) -> list[Path]:
    """Remove every temporary file a killed writer left under ``root`` (SIGKILL runs no cleanup).

    Called by the workflow's ``onstart`` hook, before any job of the run starts.  Snakemake locks
    outputs, not the directory, so another run with other outputs may be writing beside this one:
    a temporary file whose writer (named in it, :func:`writer_tag`) is alive is left alone; one
    whose writer is dead, or that names none, is removed.
    """
    gone = []
    for f in Path(root).rglob(PART_GLOB):
        if f.is_file() and not _writer_alive(f.name):
            f.unlink(missing_ok=True)
            gone.append(f)
    return gone


def atomic_write(path, writer) -> None:
    """Write ``path`` through ``writer(tmp)`` into a temporary file, then rename it into place.

    A reader never sees a half-written output.  Leftovers of an earlier, killed write of the same
    path are removed first (a path has one writer at a time: one job per output, and Snakemake's
    lock keeps a second workflow process out of the directory).  A job whose Snakemake process has
    died (killed with SIGKILL) does not move its file into place: replicate.lifeline.
    """
    path = Path(path)
    lifeline.hold()
    path.parent.mkdir(parents=True, exist_ok=True)
    for old in path.parent.glob(f".{glob.escape(path.name)}.*.part"):
        old.unlink(missing_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.{writer_tag()}.", suffix=".part")
    os.close(fd)
    try:
        writer(tmp)
        os.chmod(tmp, FILE_MODE)
        if not lifeline.alive():
            raise lifeline.Orphaned(f"{path}: not moved into place, the Snakemake run that started this job is gone")
        os.replace(tmp, path)
    except BaseException as err:
        if os.path.exists(tmp):
            os.unlink(tmp)
        if isinstance(err, OSError) and err.errno in _FULL:  # a raw "[Errno 28]" or "27" named nothing
            free = shutil.disk_usage(path.parent).free
            raise OSError(err.errno, f"{_FULL[err.errno]}: {path} not written "
                          f"({free:,} bytes free on its device; nothing half-written was left): "
                          f"{_FIX[err.errno]} and rerun") from err
        raise


#: the write errors that mean "no room", each said with the file (issue 51: EFBIG, from ``ulimit -f``, and EDQUOT
#: were raw; only a full disk was translated)
_FULL = {errno.ENOSPC: "disk full", errno.EFBIG: "file too large for this process's limit (ulimit -f)",
         errno.EDQUOT: "disk quota exceeded"}
_FIX = {errno.ENOSPC: "free space", errno.EFBIG: "raise the limit (ulimit -f unlimited)",
        errno.EDQUOT: "free space within the quota"}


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
        raise DamagedFile(
            f"{path}: damaged ({type(e).__name__}: {e}); removed: run the workflow again to rebuild it"
        ) from None


#: Arrays every shard file holds (see run_shard).
SHARD_ARRAYS = ("t", "centre", "theta", "length", "contact_steps", "meta")


def shard_damage(path, spec: dict | None = None, shard: int | None = None) -> str | None:
    """Why the shard file at ``path`` cannot be trusted, or None; cheap (reads the zip directory,
    and with ``spec`` its small ``meta`` member).

    Catches truncation and missing arrays (the zip directory sits at the file's end, and every
    member must lie inside the file); corruption inside a member is caught by its CRC-32 when
    the file is read (``load_npz``).  Given the planned ``spec`` (and ``shard``, its index), a shard
    written for other physics is untrusted too (:func:`spec_mismatch`): a late writer of an older
    plan, say, whose job outlived a killed Snakemake.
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
    if spec is None:
        return None
    try:
        with zipfile.ZipFile(path) as z, z.open("meta.npy") as fh:
            meta = json.loads(str(np.lib.format.read_array(fh, allow_pickle=False)))
    except (zipfile.BadZipFile, OSError, ValueError, KeyError) as e:
        return f"its meta cannot be read ({type(e).__name__}: {e})"
    return spec_mismatch(meta, spec, shard)


def spec_mismatch(meta: dict, spec: dict, shard: int | None = None) -> str | None:
    """Why a shard whose ``meta`` (:func:`shard_meta`) was read is not shard ``shard`` of the run
    ``spec`` the plan asks for, or None.  Compared: everything the shards depend on
    (``scenarios.sim_spec``: chamber, model, Pe, rods, durations, frames, start, seed, name)."""

    got = meta.get("spec") if isinstance(meta, dict) else None
    if not isinstance(got, dict):
        return "it carries no run spec"
    diff = differences(json.loads(json.dumps(sim_spec(spec))), json.loads(json.dumps(sim_spec(got))))
    if diff:
        return (f"it holds run {got.get('name')!r} with other settings than the plan's run {spec.get('name')!r} "
                f"(differing: {', '.join(diff[:6])}{' ...' if len(diff) > 6 else ''})")
    if shard is not None and meta.get("shard") != shard:
        return f"it holds shard {meta.get('shard')!r} of the run, not shard {shard}"
    return None


def rods(data: dict) -> list[dict]:
    """The rods (lanes) of one loaded shard file, each as a dict of 1-D frame arrays (t, centre, theta, length,
    contact_steps)."""
    th = data["theta"]
    if th.ndim == 1:  # a one-rod record
        return [data]
    return [{"t": data["t"], "centre": data["centre"][:, i], "theta": th[:, i], "length": data["length"][:, i],
             "contact_steps": data["contact_steps"][:, i]} for i in range(th.shape[1])]


def shard_meta(data: dict) -> dict:
    return json.loads(str(data["meta"]))
