"""Movies S4-S6 (replicate.animation, target movies): what is drawn where, and the encoded files as
ffmpeg reads them back."""
from __future__ import annotations

import json
import os
import stat

import numpy as np
import pytest
from conftest import ROOT, build_in_checkout
from PIL import Image

from replicate import animation, geometry, simio


def _scene(n=41, interval=0.25):
    ch = geometry.square(40.0)
    t = np.arange(n) * interval
    head = np.stack([20.0 + 10.0 * np.cos(0.2 * t), 20.0 + 10.0 * np.sin(0.2 * t)], -1)
    tail = head - [15.0, 0.0]
    return ch, animation.scene(ch, head, tail, interval, 3.0, "test: square", px_per_mm=8.0)


def test_a_frame_shows_the_rod_its_head_and_the_chamber_where_they_are():
    ch, sc = _scene()
    i = 20
    img = sc.frame(i)
    assert img.shape == sc.background.shape and img.dtype == np.uint8
    assert img.shape[0] % 16 == 0 and img.shape[1] % 16 == 0  # H.264 macroblocks: ffmpeg never rescales
    hc, hr = np.floor(sc.head[i]).astype(int)
    assert tuple(img[hr, hc]) == animation.COLOURS["head"]  # the head disc
    mid = np.floor((sc.head[i] + sc.tail[i]) / 2).astype(int)
    assert tuple(img[mid[1], mid[0]]) == animation.COLOURS["rod"]  # the body
    # far from rod, trail and text the frame is the background, and the background is the regions
    lay = animation.layout(ch, 8.0, 2.0, 36)
    for xy, colour in (
        ((20.0, 5.0), "centre"),
        ((20.0, 0.8), "boundary"),
        ((0.6, 0.6), "corner"),
        ((-1.5, 20.0), "outside"),
    ):
        c, r = np.floor(lay.px(np.array(xy))).astype(int)
        assert tuple(img[r, c]) == tuple(sc.background[r, c]) == animation.COLOURS[colour], (xy, colour)
    # the trail: the head's position 10 frames back is drawn in a blend towards the trail colour
    c, r = np.floor(sc.head[i - 10]).astype(int)
    assert tuple(img[r, c]) != tuple(sc.background[r, c])
    # and a frame drawn before the trail's start differs from a later one only near the rod
    assert not np.array_equal(sc.frame(0), img)


def test_a_movie_reads_back_with_its_frames_duration_poster_and_provenance(tmp_path):
    _, sc = _scene(n=41)
    mp4, png = tmp_path / "m.mp4", tmp_path / "m.png"
    info = animation.render(str(mp4), str(png), sc, 40.0, metadata={"git_commit": "abc123"})
    frames, secs = animation.read_back(str(mp4))
    assert frames == info["frames"] == 41
    assert secs == pytest.approx(41 / 40.0, abs=0.03)
    assert info["simulated_s"] == pytest.approx(10.0)
    poster = Image.open(png)
    assert poster.size == (sc.background.shape[1], sc.background.shape[0])
    assert poster.text["git_commit"] == "abc123"
    assert np.array_equal(np.asarray(poster.convert("RGB")), sc.frame(40))  # the last frame, lossless
    for f in (mp4, png):
        assert stat.S_IMODE(os.stat(f).st_mode) == simio.FILE_MODE  # readable by others, as the umask says
    assert not list(tmp_path.glob(".*.part"))


def test_frames_at_picks_the_movie_frames_or_names_the_first_missing_one():
    t = np.round(np.arange(0, 20.0001, 0.25), 10)
    idx = animation.frames_at(t, 5.0, 10.0, 0.5)
    assert np.allclose(t[idx], np.arange(5.0, 15.0001, 0.5))
    with pytest.raises(ValueError, match=r"no recorded frame at t = 5.1 s"):
        animation.frames_at(np.round(np.arange(0, 20.0001, 0.25), 10), 5.1, 1.0, 0.5)


@pytest.fixture(scope="module")
def built_movies():
    r = build_in_checkout("movies", timeout=1800)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    return ROOT / "results" / "movies"


@pytest.mark.parametrize("movie", ["S4", "S5", "S6"])
def test_the_movies_are_600_s_at_4_fps_played_at_40_fps(built_movies, movie):
    """SI, "Movies": 600 s of simulated time at 4 fps, played at 40 fps: 2401 frames (t = 0 and 600
    s both shown), 60 s of movie; checked by decoding the file, not by trusting what was written."""
    frames, secs = animation.read_back(str(built_movies / f"{movie}.mp4"))
    assert frames == 2401
    assert secs == pytest.approx(2401 / 40.0, abs=0.05)
    meta = json.loads((built_movies / f"{movie}.json").read_text())
    assert meta["read_back_frames"] == frames and meta["fps"] == 40.0 and meta["frame_interval_s"] == 0.25
    assert meta["simulated_s"] == pytest.approx(600.0)
    assert Image.open(built_movies / f"{movie}.png").size == (meta["width"], meta["height"])
