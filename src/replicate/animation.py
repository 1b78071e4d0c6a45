"""Movies S4-S6 (SI, "Movies"): the frames a simulation recorded, drawn and encoded as H.264.

Nothing here simulates.  A movie is made from the head and tail positions of one rod, sampled
from its recorded frames at the movie's frame interval (the SI: 4 fps of simulated time, 600 s,
played at 40 fps, so a 60 s movie).  Each frame shows

* the chamber (outside grey, outline black) with the analysis regions shaded as
  ``Chamber.region`` defines them: concave-corner regions (radius d_c) orange, the boundary strip
  (width d_b = d_c / sqrt 2) blue;
* the rod as a segment from tail to head, the head as a red disc;
* a fading trail of the head (the last ``trail_s`` seconds, opacity falling linearly to 0);
* the time since the movie's start and a one-line title.

Speed: the background (regions, outline, title) is drawn once; per frame a numba kernel blends
the trail, rod and head (antialiased by distance to the segment) and the time's glyphs (rendered
once with Pillow) onto a copy of it (~0.2 ms), and the frame is piped to the ffmpeg binary that
``imageio-ffmpeg`` ships (libx264, yuv420p, one encoder thread, so the cost measured is one
core's).  All three movies together take well under a minute on one core (docs/usage.md, "Movies").

Pixel grid: ``px_per_mm`` pixels per mm, the chamber's bounding box plus ``margin_mm`` on each
side, a header strip above it for the title and the clock; width and height rounded up to a
multiple of 16 (H.264 macroblocks), so ffmpeg never rescales.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from . import geometry, kernel_cache, simio

#: RGB colours (0-255) of the movie's elements
COLOURS = {
    "outside": (200, 200, 200), "centre": (255, 255, 255), "boundary": (214, 232, 248),
    "corner": (253, 219, 180), "outline": (0, 0, 0), "rod": (40, 40, 40), "head": (214, 39, 40),
    "trail": (31, 119, 180), "text": (0, 0, 0),
}
_GLYPHS = "0123456789.ts= "


@dataclass(frozen=True)
class Layout:
    """mm -> pixel map of a movie: column = (x - x0) s, row = header + (y1 - y) s."""

    x0: float
    y1: float
    scale: float      # px per mm
    header: int       # px above the chamber's box
    width: int
    height: int

    def px(self, xy: np.ndarray) -> np.ndarray:
        """(..., 2) positions in mm -> (..., 2) (column, row) pixel coordinates (float)."""
        xy = np.asarray(xy, float)
        return np.stack([(xy[..., 0] - self.x0) * self.scale, self.header + (self.y1 - xy[..., 1]) * self.scale], -1)


def layout(chamber: geometry.Chamber, px_per_mm: float, margin_mm: float, header_px: int) -> Layout:
    xmin, ymin, xmax, ymax = chamber.bounding_box
    x0, y1 = xmin - margin_mm, ymax + margin_mm
    w = (xmax - xmin + 2 * margin_mm) * px_per_mm
    h = (ymax - ymin + 2 * margin_mm) * px_per_mm + header_px
    return Layout(x0, y1, float(px_per_mm), int(header_px), int(16 * math.ceil(w / 16)), int(16 * math.ceil(h / 16)))


def _font(size_px: int):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size_px)  # Pillow's scalable default font (FreeType)
    except (TypeError, OSError):  # an old Pillow or no FreeType: the fixed bitmap font
        return ImageFont.load_default()


def text_line(text: str, size_px: int) -> np.ndarray:
    """Coverage (0..1) of one line of ``text`` in Pillow's default font: rows = ascent + descent,
    the baseline at row ``ascent`` (so lines drawn at the same row share a baseline)."""
    from PIL import Image, ImageDraw

    font = _font(size_px)
    try:
        ascent, descent = font.getmetrics()
    except AttributeError:  # bitmap font
        ascent, descent = size_px, 2
    w = max(1, int(math.ceil(font.getlength(text)))) if text.strip() else max(1, size_px // 3 * len(text))
    img = Image.new("L", (w, ascent + descent), 0)
    try:
        ImageDraw.Draw(img).text((0, ascent), text, fill=255, font=font, anchor="ls")
    except (ValueError, TypeError):  # a bitmap font has no anchors
        ImageDraw.Draw(img).text((0, 0), text, fill=255, font=font)
    return np.asarray(img, float) / 255.0


def glyph_atlas(size_px: int) -> tuple[np.ndarray, np.ndarray]:
    """Masks of the clock's characters on a common baseline: (atlas (G, h, w_max), widths (G,))."""
    masks = [text_line(c, size_px) for c in _GLYPHS]
    atlas = np.zeros((len(masks), max(m.shape[0] for m in masks), max(m.shape[1] for m in masks)))
    for g, m in enumerate(masks):
        atlas[g, : m.shape[0], : m.shape[1]] = m
    return atlas, np.array([m.shape[1] for m in masks], np.int64)


def font_px(lay: Layout) -> int:
    """Text size of the header (px)."""
    return max(10, lay.header // 2 - 2)


def background(chamber: geometry.Chamber, d_c: float, lay: Layout, title: str, outline_px: float = 2.0) -> np.ndarray:
    """The still part of every frame: (height, width, 3) uint8."""
    rows, cols = np.mgrid[0:lay.height, 0:lay.width]
    x = lay.x0 + (cols + 0.5) / lay.scale
    y = lay.y1 - (rows + 0.5 - lay.header) / lay.scale
    p = np.stack([x.ravel(), y.ravel()], -1)
    img = np.empty((p.shape[0], 3), float)
    img[:] = COLOURS["outside"]
    inside = chamber.contains(p, tol=0.0)
    reg, _ = chamber.region(p[inside], d_c)
    shade = np.array([COLOURS["centre"], COLOURS["boundary"], COLOURS["corner"]], float)
    img[inside] = shade[reg]  # geometry.REGION_CENTRE, REGION_BOUNDARY, REGION_CORNER = 0, 1, 2
    # outline: coverage from the distance to the boundary, antialiased over one pixel
    dist_px = np.abs(chamber.signed_distance(p)) * lay.scale
    cover = np.clip(outline_px / 2 + 0.5 - dist_px, 0.0, 1.0)[:, None]
    img = img * (1 - cover) + np.array(COLOURS["outline"], float) * cover
    img = img.reshape(lay.height, lay.width, 3)
    img[: lay.header] = 255.0
    m = text_line(title, font_px(lay))
    # the clock (right of the header, 12 glyphs "t = 9999.99 s") keeps its room: a longer title is cut
    room = lay.width - 8 - 6 - int(np.ceil(font_px(lay) * 0.62 * 12)) - 8
    h, w = min(m.shape[0], lay.header), max(0, min(m.shape[1], room))
    _blend_mask(img, m[:h, :w], 6, max(0, (lay.header - m.shape[0]) // 2), np.array(COLOURS["text"], float))
    return np.round(img).astype(np.uint8)


def _blend_mask(img, mask, col, row, rgb):
    h, w = mask.shape
    sub = img[row:row + h, col:col + w]
    a = mask[: sub.shape[0], : sub.shape[1], None]
    sub[:] = sub * (1 - a) + rgb * a


# ---------------------------------------------------------------------- per-frame kernels
@njit(cache=True)
def _blend(img, row, col, a, r, g, b):
    """img[row, col] += a (colour - img[row, col]), rounded to the nearest of 0..255."""
    for k, c in ((0, r), (1, g), (2, b)):
        v = img[row, col, k] + a * (c - img[row, col, k]) + 0.5
        img[row, col, k] = 255 if v >= 255.0 else (0 if v <= 0.0 else np.uint8(v))


@njit(cache=True)
def _segment(img, x0, y0, x1, y1, half, r, g, b, alpha):
    """Blend a segment of half-width ``half`` px (antialiased: coverage = half + 0.5 - distance)
    from (x0, y0) to (x1, y1) (column, row) onto img (uint8 RGB) with opacity ``alpha``."""
    H, W = img.shape[0], img.shape[1]
    c0 = max(0, int(math.floor(min(x0, x1) - half - 1)))
    c1 = min(W - 1, int(math.ceil(max(x0, x1) + half + 1)))
    r0 = max(0, int(math.floor(min(y0, y1) - half - 1)))
    r1 = min(H - 1, int(math.ceil(max(y0, y1) + half + 1)))
    dx, dy = x1 - x0, y1 - y0
    L2 = dx * dx + dy * dy
    for row in range(r0, r1 + 1):
        py = row + 0.5
        for col in range(c0, c1 + 1):
            px = col + 0.5
            s = 0.0
            if L2 > 0.0:
                s = ((px - x0) * dx + (py - y0) * dy) / L2
                s = min(1.0, max(0.0, s))
            ex, ey = px - (x0 + s * dx), py - (y0 + s * dy)
            cov = half + 0.5 - math.sqrt(ex * ex + ey * ey)
            if cov > 0.0:
                _blend(img, row, col, alpha * min(1.0, cov), r, g, b)


@njit(cache=True)
def draw_frame(out, head, tail, i, trail_n, colours, widths_px, clock, atlas, gw, clock_col, clock_row):
    """Draw frame ``i`` onto ``out`` (uint8 RGB, holding the background): the head's trail over the
    previous ``trail_n`` frames (opacity falling linearly from 0.85 to 0), the rod, the head and
    the clock text.  head, tail: (n, 2) pixel coordinates; colours: rows trail, rod, head, text
    (RGB 0-255); widths_px: trail and rod half-widths, head radius; clock: glyph indices; atlas,
    gw: the glyphs (:func:`glyph_atlas`).  Each element is blended onto the 8-bit image in turn."""
    H, W = out.shape[0], out.shape[1]
    first = max(1, i - trail_n + 1)
    for j in range(first, i + 1):
        a = 0.85 * (1.0 - (i - j) / trail_n)
        _segment(out, head[j - 1, 0], head[j - 1, 1], head[j, 0], head[j, 1], widths_px[0],
                 colours[0, 0], colours[0, 1], colours[0, 2], a)
    _segment(
        out,
        tail[i, 0],
        tail[i, 1],
        head[i, 0],
        head[i, 1],
        widths_px[1],
        colours[1, 0],
        colours[1, 1],
        colours[1, 2],
        1.0,
    )
    _segment(
        out,
        head[i, 0],
        head[i, 1],
        head[i, 0],
        head[i, 1],
        widths_px[2],
        colours[2, 0],
        colours[2, 1],
        colours[2, 2],
        1.0,
    )
    col0 = clock_col
    for g in clock:
        for row in range(atlas.shape[1]):
            rr = clock_row + row
            if rr >= H:
                break
            for c in range(gw[g]):
                cc = col0 + c
                if cc < W and atlas[g, row, c] > 0.0:
                    _blend(out, rr, cc, atlas[g, row, c], colours[3, 0], colours[3, 1], colours[3, 2])
        col0 += gw[g]


def clock_indices(t: float) -> np.ndarray:
    return np.array([_GLYPHS.index(c) for c in f"t = {t:6.2f} s"], np.int64)


def frames_at(t: np.ndarray, start: float, duration: float, interval: float) -> np.ndarray:
    """Indices of the recorded frames at start, start + interval, ... start + duration (s): the
    recorded times must contain every one of them (to 1e-6 s), else ValueError names the first
    missing one (a run recorded more coarsely than the movie's frame interval)."""
    want = start + interval * np.arange(int(round(duration / interval)) + 1)
    idx = np.clip(np.searchsorted(t, want - 1e-6), 0, len(t) - 1)
    bad = np.abs(t[idx] - want) > 1e-6
    if bad.any():
        raise ValueError(
            f"movie frames: no recorded frame at t = {want[bad][0]:g} s "
            f"(frames every {np.median(np.diff(t)):g} s from {t[0]:g} to {t[-1]:g} s; "
            f"the movie needs one every {interval:g} s)"
        )
    return idx


@dataclass
class Scene:
    """Everything the frames of one movie share, prepared once (:func:`scene`)."""

    background: np.ndarray
    head: np.ndarray          # (n, 2) pixel coordinates
    tail: np.ndarray
    interval: float           # s of simulated time between frames
    trail_n: int
    colours: np.ndarray
    widths: np.ndarray
    atlas: np.ndarray
    glyph_widths: np.ndarray
    clock_col: int
    clock_row: int

    def frame(self, i: int, out: np.ndarray | None = None) -> np.ndarray:
        """Frame ``i`` (RGB uint8, height x width x 3)."""
        out = np.empty_like(self.background) if out is None else out
        np.copyto(out, self.background)
        # through kernel_cache: a damaged numba cache is emptied and the kernel compiled again (issue 51)
        kernel_cache.call(draw_frame, out, self.head, self.tail, i, self.trail_n, self.colours, self.widths,
                          clock_indices(i * self.interval), self.atlas, self.glyph_widths, self.clock_col,
                          self.clock_row)
        return out


def scene(
    chamber: geometry.Chamber,
    head_mm: np.ndarray,
    tail_mm: np.ndarray,
    interval: float,
    d_c: float,
    title: str,
    *,
    px_per_mm: float = 10.0,
    margin_mm: float = 2.0,
    header_px: int = 36,
    trail_s: float = 30.0,
) -> Scene:
    """Prepare the movie of head_mm, tail_mm ((n, 2) in mm, one pair per ``interval`` s of
    simulated time): background, pixel coordinates, glyphs, sizes (rod half-width 0.16 mm,
    head radius 0.5 mm, trail half-width 0.1 mm, at least 1 px)."""
    lay = layout(chamber, px_per_mm, margin_mm, header_px)
    atlas, gw = glyph_atlas(font_px(lay))
    return Scene(
        background=background(chamber, d_c, lay, title),
        head=lay.px(head_mm),
        tail=lay.px(tail_mm),
        interval=float(interval),
        trail_n=max(1, int(round(trail_s / interval))),
        colours=np.array([COLOURS[k] for k in ("trail", "rod", "head", "text")], float),
        widths=np.array([max(1.0, 0.1 * px_per_mm), max(1.0, 0.16 * px_per_mm), max(1.5, 0.5 * px_per_mm)]),
        atlas=atlas,
        glyph_widths=gw,
        clock_col=lay.width - int(gw[clock_indices(9999.99)].sum()) - 8,
        clock_row=max(0, (lay.header - atlas.shape[1]) // 2),
    )


def render(path: str, poster: str, sc: Scene, fps: float, *, crf: int = 23, poster_index: int | None = None,
           metadata: dict | None = None) -> dict:
    """Encode every frame of ``sc`` as an H.264 mp4 (yuv420p, ``fps`` frames per second of movie,
    libx264 ``-crf crf -preset veryfast`` on one thread (of the fast presets the one with the smallest
    file; measured: docs/performance.md, "Measured costs behind design choices"), moov atom first so a browser can start
    playing before the end has loaded) and the poster frame (default: the last) as PNG; both
    written atomically, ``metadata`` in both.  Returns what was written and the seconds spent."""
    import time

    import imageio_ffmpeg
    from PIL import Image, PngImagePlugin


    t_start = time.perf_counter()
    n = len(sc.head)
    H, W = sc.background.shape[:2]
    frame = np.empty_like(sc.background)
    poster_i = n - 1 if poster_index is None else int(poster_index)
    poster_frame = sc.frame(poster_i)
    meta = {str(k): str(v) for k, v in (metadata or {}).items()}
    spent = {"draw": 0.0}

    def write_mp4(tmp):
        w = imageio_ffmpeg.write_frames(
            tmp,
            (W, H),
            fps=fps,
            codec="libx264",
            macro_block_size=16,
            quality=None,
            output_params=[
                "-crf",
                str(int(crf)),
                "-preset",
                "veryfast",
                "-threads",
                "1",
                "-movflags",
                "+faststart",
                "-f",
                "mp4",
                *[a for k, v in meta.items() for a in ("-metadata", f"{k}={v}")],
            ],
            ffmpeg_log_level="error",
        )
        w.send(None)
        for i in range(n):
            s = time.perf_counter()
            sc.frame(i, frame)
            spent["draw"] += time.perf_counter() - s
            w.send(frame)
        w.close()

    simio.atomic_write(path, write_mp4)
    info = PngImagePlugin.PngInfo()
    for k, v in meta.items():
        info.add_text(k, v)
    simio.atomic_write(poster, lambda tmp: Image.fromarray(poster_frame).save(tmp, format="PNG", pnginfo=info))
    return {"frames": n, "fps": float(fps), "width": W, "height": H, "simulated_s": (n - 1) * sc.interval,
            "frame_interval_s": sc.interval, "poster_index": poster_i, "draw_s": spent["draw"],
            "total_s": time.perf_counter() - t_start}


def read_back(path: str) -> tuple[int, float]:
    """(frames, seconds) of an encoded movie, as ffmpeg decodes it (imageio_ffmpeg.count_frames_and_secs)."""
    import imageio_ffmpeg

    n, secs = imageio_ffmpeg.count_frames_and_secs(path)
    return int(n), float(secs)
