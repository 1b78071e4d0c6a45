"""Result files: written whole or not at all, with the mode the umask gives."""
import os
import stat

import numpy as np
import pytest

from replicate import simio


def test_outputs_get_the_umask_mode(tmp_path):
    old = os.umask(0o022)
    try:
        mode = 0o666 & ~0o022
        simio.FILE_MODE, saved = mode, simio.FILE_MODE  # the module reads the umask once, at import
        simio.save_json(tmp_path / "a.json", {"x": 1})
        simio.save_npz(tmp_path / "b.npz", x=np.arange(3))
        simio.save_text(tmp_path / "c.md", "x\n")
    finally:
        simio.FILE_MODE = saved
        os.umask(old)
    for name in ("a.json", "b.npz", "c.md"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == 0o644, name


def test_failed_write_leaves_nothing(tmp_path):
    def broken(tmp):
        with open(tmp, "w") as fh:
            fh.write("half")
        raise RuntimeError("interrupted")

    with pytest.raises(RuntimeError):
        simio.atomic_write(tmp_path / "x.json", broken)
    assert list(tmp_path.iterdir()) == []


def test_leftovers_of_a_killed_write_are_removed(tmp_path):
    """Issue 12, item 11: SIGKILL during a save leaves `.name.XXXX.part`; the next write of that
    path removes it, and the workflow's onstart hook removes every one under results/."""
    (tmp_path / "sub").mkdir()
    stale = [tmp_path / ".x.json.abc123.part", tmp_path / "sub" / ".y.npz.zz.part"]
    for f in stale:
        f.write_text("half")
    keep = tmp_path / ".x.json.txt"
    keep.write_text("not ours")
    simio.save_json(tmp_path / "x.json", {"a": 1})
    assert not stale[0].exists() and stale[1].exists()
    assert simio.remove_stale_parts(tmp_path) == [stale[1]]
    assert sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) == [".x.json.txt", "x.json"]


def test_an_analysis_file_is_trusted_only_for_what_it_was_made_from(tmp_path):
    """Issue 39, item 2: an analysis file copied over another key's (d_c 2.5 over d_c 2.0), or left
    by older code, is refused with the file and what differs; its own run and analysis pass."""
    import json

    from replicate import analysis

    spec = {"name": "square_pe13", "chamber": {"shape": "square", "size_mm": 40.0}, "Pe": 13.0, "n_shards": 1,
            "lanes": 2, "shard_duration_s": 1000.0, "record_interval_s": 0.1, "burn_in_s": 200.0, "seed": 1,
            "model": {"dt": 0.005}}
    params = {"d_c_mm": 2.5, "sample_interval_s": 1.0, "contact_rule": "within_db", "stay_end_rule": "min_exit",
              "min_exit_s": 0.0, "burn_in_s": 200.0, "tau_split_s": 35.0}
    path = tmp_path / "a.npz"
    arrays = {k: np.zeros(3) for k in analysis.FIELDS}
    made = np.array(json.dumps(analysis.made_from(spec, params)))
    simio.save_npz(path, **arrays, made_from=made)
    a = analysis.Analysis.load(path, spec, dict(params, tau_split_s=10.0))  # a fit key: not what it is made from
    assert isinstance(a, analysis.Analysis) and a["stay_tau"].shape == (3,)
    with pytest.raises(ValueError, match=r"a\.npz is not run 'square_pe13'.*differing: analysis\.d_c_mm"):
        analysis.Analysis.load(path, spec, dict(params, d_c_mm=2.0))
    with pytest.raises(ValueError, match="differing: spec.Pe"):
        analysis.Analysis.load(path, dict(spec, Pe=30.0), params)
    simio.save_npz(path, **arrays)
    with pytest.raises(ValueError, match="records no run and analysis settings"):
        analysis.Analysis.load(path, spec, params)
    # made by code whose analysis had other arrays: refused by name, not met as a KeyError in a figure
    simio.save_npz(path, **{k: v for k, v in arrays.items() if k != "stay_t0"}, extra=np.zeros(1), made_from=made)
    with pytest.raises(ValueError, match=r"a\.npz is not run .*missing stay_t0; unknown extra \(.*made by other code"):
        analysis.Analysis.load(path, spec, params)


def test_an_analysis_is_its_arrays_by_name_read_only_and_saved_whole(tmp_path):
    """The Analysis type (issue 50, item 2): exactly FIELDS (with its file's FILE_FIELDS), read by name,
    read-only, written and read back whole."""
    import json

    from replicate import analysis

    arrays = {k: np.arange(2.0) for k in analysis.FIELDS}
    a = analysis.Analysis(arrays)
    assert list(a) == list(analysis.FIELDS) and a.n_rods == 2 and a.get("nothing") is None
    with pytest.raises(TypeError):
        a["stay_tau"] = np.zeros(1)
    with pytest.raises(ValueError, match="missing side_mm"):
        analysis.Analysis({k: v for k, v in arrays.items() if k != "side_mm"})
    spec = {"name": "r", "chamber": {}, "Pe": 1.0, "model": {}, "n_shards": 1, "lanes": 2, "shard_duration_s": 1.0,
            "record_interval_s": 1.0, "burn_in_s": 0.0, "seed": 1}
    params = {k: 1.0 for k in analysis.ANALYSIS_KEYS}
    meta = {"experiment": "r", "shard": 0, "spec": {k: v for k, v in spec.items() if k != "burn_in_s"}}
    shard = {"meta": np.array(json.dumps(meta))}
    a.with_file_fields(spec, params, [shard]).save(tmp_path / "a.npz")
    b = analysis.Analysis.load(tmp_path / "a.npz", spec, params)
    assert list(b) == [*analysis.FIELDS, *analysis.FILE_FIELDS]
    assert all((b[k] == a[k]).all() for k in analysis.FIELDS)


def test_a_concurrent_runs_live_temporary_file_is_left_alone(tmp_path):
    """Issue 39, item 7: the onstart clean-up of another run removes a temporary file only where its
    writer is dead (a movie being written beside a scenario's fig3b was deleted before)."""
    import subprocess
    import sys

    live = tmp_path / f".S4.mp4.{simio.writer_tag()}.abc.part"  # this process: alive
    dead_proc = subprocess.Popen([sys.executable, "-c", "pass"])
    dead_proc.wait()
    dead = tmp_path / f".S5.mp4.w{dead_proc.pid}s1.abc.part"
    for f in (live, dead):
        f.write_text("half")
    assert simio.remove_stale_parts(tmp_path) == [dead]
    assert live.exists()


def test_a_full_disk_is_named_and_leaves_nothing(tmp_path):
    """Issue 39, item 8: a full disk ended a job with a raw "[Errno 28]" and an empty log."""
    import errno

    def full(tmp):
        with open(tmp, "w") as fh:
            fh.write("half")
        raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(OSError, match=r"disk full: .*x\.json not written \([\d,]+ bytes free.*free space and rerun"):
        simio.atomic_write(tmp_path / "x.json", full)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("code, words", [("EFBIG", "file too large for this process's limit"),
                                         ("EDQUOT", "disk quota exceeded")])
def test_a_file_size_limit_or_a_quota_is_named_like_a_full_disk(tmp_path, code, words):
    """Issue 51: ``ulimit -f`` gave a raw "Errno 27 File too large" that named no file; a quota likewise."""
    import errno

    def stopped(tmp):
        with open(tmp, "w") as fh:
            fh.write("half")
        raise OSError(getattr(errno, code), "raw")

    with pytest.raises(OSError, match=rf"{words}.*: .*x\.json not written .*nothing half-written was left"):
        simio.atomic_write(tmp_path / "x.json", stopped)
    assert list(tmp_path.iterdir()) == []
