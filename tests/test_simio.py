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
