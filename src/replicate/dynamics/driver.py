"""The Python side of a run: validation, allocation and the kernel calls (:func:`simulate_lanes`,
:func:`simulate`, :func:`step_once`), and the recorded frames (:class:`Lanes`, :class:`Trajectory`).
Randomness comes in as a ``numpy.random.Generator``.  Units: mm, s, rad.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry import Chamber
from ..walls import body_clearance, outside_distance
from .lanes import Draws, KernelChamber, Record, advance_lanes, advance_points
from .model import N_COUNTERS, N_STATE, S_C, S_MB, S_MH, S_MT, S_S, RodModel
from .starts import check_initial, random_initial_state
from .step import attempt


# ====================================================================== public wrapper
@dataclass
class Trajectory:
    """Recorded frames of one run.  Angles in rad (theta unwrapped), lengths in mm, times in s."""

    t: np.ndarray
    centre: np.ndarray  # (F, 2)
    theta: np.ndarray
    length: np.ndarray
    contact_steps: np.ndarray  # steps with the head rule active since the previous frame
    final_state: np.ndarray  # [x, y, theta, l] after the last step: the next shard's start
    counters: dict

    @property
    def axis(self) -> np.ndarray:
        return np.stack([np.cos(self.theta), np.sin(self.theta)], -1)

    @property
    def head(self) -> np.ndarray:
        return self.centre + 0.5 * self.length[:, None] * self.axis

    @property
    def tail(self) -> np.ndarray:
        return self.centre - 0.5 * self.length[:, None] * self.axis

    @property
    def contact(self) -> np.ndarray:
        """Wall-contact flag per frame: the head rule acted since the previous frame."""
        return self.contact_steps > 0


def _steps(duration: float, dt: float, name: str) -> int:
    n = duration / dt
    k = int(round(n))
    if not (math.isfinite(n) and k >= 0 and abs(n - k) <= 1e-9 * max(1.0, n)):
        raise ValueError(f"{name}: got {duration!r} s, allowed: a whole multiple (>= 0) of dt={dt!r} s")
    return k


@dataclass
class Lanes:
    """Recorded frames of L rods simulated together (one lane each).  Units as :class:`Trajectory`.

    ``frames`` (F, L, 5): x, y, theta (unwrapped), l, head-rule steps since the previous frame.
    """

    t: np.ndarray
    frames: np.ndarray
    final_state: np.ndarray  # (L, 4)
    counters: (
        np.ndarray
    )  # (L, N_COUNTERS): steps, contact_steps, tail_rejections, tail_failures, exact_placements, body_rejections

    COUNTER_NAMES = (
        "steps",
        "contact_steps",
        "tail_rejections",
        "tail_failures",
        "exact_placements",
        "body_rejections",
    )

    @property
    def n_lanes(self) -> int:
        return self.frames.shape[1]

    def counter_totals(self) -> dict:
        return {k: int(v) for k, v in zip(self.COUNTER_NAMES, self.counters.sum(0))}

    def lane(self, i: int) -> Trajectory:
        f = self.frames[:, i]
        return Trajectory(
            t=self.t,
            centre=f[:, :2].copy(),
            theta=f[:, 2].copy(),
            length=f[:, 3].copy(),
            contact_steps=f[:, 4].astype(np.int64),
            final_state=self.final_state[i].copy(),
            counters={k: int(v) for k, v in zip(self.COUNTER_NAMES, self.counters[i])},
        )


#: Rod-steps per kernel call when a run is driven in pieces (progress reports between them).
STEPS_PER_CALL = 20_000_000


def _lane_state(init: np.ndarray, kind, walls, radius, convex) -> np.ndarray:
    """The kernel's lane state S (N_STATE, L) from start states (L, 4): rows S_X, S_Y, S_TH, S_L (x, y,
    theta, l), cos and sin, and the exact head, tail and body margins inside (for the non-convex
    far-from-wall test)."""
    lanes = init.shape[0]
    S = np.empty((N_STATE, lanes))
    S[:4] = init.T  # (rows S_X, S_Y, S_TH, S_L)
    S[S_C] = np.cos(init[:, 2])
    S[S_S] = np.sin(init[:, 2])
    for i in range(lanes):
        hx, hy = init[i, 0] + 0.5 * init[i, 3] * S[S_C, i], init[i, 1] + 0.5 * init[i, 3] * S[S_S, i]
        tx, ty = init[i, 0] - 0.5 * init[i, 3] * S[S_C, i], init[i, 1] - 0.5 * init[i, 3] * S[S_S, i]
        S[S_MH, i] = -outside_distance(hx, hy, kind, walls, radius, convex)
        S[S_MT, i] = -outside_distance(tx, ty, kind, walls, radius, convex)
        S[S_MB, i] = body_clearance(tx, ty, hx, hy, kind, walls)
    return S


def simulate_lanes(
    chamber: Chamber,
    model: RodModel,
    duration: float,
    rng: np.random.Generator,
    lanes: int = 1,
    record_interval: float | None = None,
    initial: np.ndarray | None = None,
    noise: np.ndarray | None = None,
    progress=None,
) -> Lanes:
    """Simulate ``lanes`` independent rods together for ``duration`` seconds each.

    Parameters
    ----------
    chamber, model      as :func:`simulate`; the model is validated here
    duration : float    s per rod, a whole multiple of ``model.dt``
    rng : Generator     the only source of randomness: initial states (lane by lane,
                        when ``initial`` is None), then every step's normals for all lanes
    lanes : int         number of rods L (>= 1): a layout choice, part of the run's
                        definition (the draws are interleaved by lane), never taken from
                        the number of cores
    record_interval     s between frames, a whole multiple of dt (default: dt)
    initial : (L, 4)    start states [x, y, theta, l]; default uniform (random_initial_state)
    noise : (L, M, 4)   pre-drawn standard normals per lane instead of ``rng`` (for tests)
    progress            called as progress(steps_done, steps_total) after each kernel call
                        (a run is advanced in calls of about STEPS_PER_CALL rod-steps; the
                        pieces continue the same state and stream, so the result does not
                        depend on them)
    """
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f"rng: got {type(rng).__name__}, allowed: a numpy.random.Generator")
    model.validate()
    if not isinstance(chamber, Chamber):
        raise ValueError(f"chamber: got {type(chamber).__name__}, allowed: a replicate.geometry.Chamber")
    if not (isinstance(lanes, (int, np.integer)) and not isinstance(lanes, bool) and 1 <= lanes <= 1_000_000):
        raise ValueError(f"lanes: got {lanes!r}, allowed: an integer in [1, 1000000]")
    lanes = int(lanes)
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration >= 0):
        raise ValueError(f"duration: got {duration!r}, allowed: a finite time >= 0 s")
    nsteps = _steps(duration, model.dt, "duration")
    record_interval = model.dt if record_interval is None else record_interval
    if not (isinstance(record_interval, (int, float)) and math.isfinite(record_interval) and record_interval > 0):
        raise ValueError(f"record_interval: got {record_interval!r}, allowed: a time > 0 s, a whole multiple of dt")
    every = _steps(record_interval, model.dt, "record_interval")
    if every < 1:
        raise ValueError(
            f"record_interval: got {record_interval!r}, allowed: a whole multiple >= 1 of dt={model.dt!r} s"
        )
    if initial is None:
        init = np.array([random_initial_state(chamber, model, rng) for _ in range(lanes)])
    else:
        arr = np.asarray(initial, dtype=float)
        if arr.shape != (lanes, 4):
            raise ValueError(
                f"initial: got shape {arr.shape}, allowed: ({lanes}, 4) states [x, y, theta, l], one per lane"
            )
        init = np.array([check_initial(chamber, model, row) for row in arr])
    use_noise = noise is not None
    noise_arr = np.ascontiguousarray(noise, dtype=float) if use_noise else np.zeros((lanes, 1, 4))
    if use_noise and (noise_arr.ndim != 3 or noise_arr.shape[0] != lanes or noise_arr.shape[2] != 4):
        raise ValueError(f"noise: got shape {noise_arr.shape}, allowed: ({lanes}, M, 4) standard normals")
    kind, walls, radius, convex = chamber.kernel_args()
    S = _lane_state(init, kind, walls, radius, convex)
    nframes = nsteps // every + 1
    out = np.empty((nframes, lanes, 5))
    out[0, :, :4] = init
    out[0, :, 4] = 0.0
    counters = np.zeros((lanes, N_COUNTERS), dtype=np.int64)
    csince = np.zeros(lanes, dtype=np.int64)
    kn = np.zeros(lanes, dtype=np.int64)
    p = model.kernel_params()
    ch = KernelChamber(kind, walls, radius, convex, chamber.convex_cover)
    draws, record = Draws(noise_arr, use_noise, kn), Record(out, counters, csince)
    # calls of whole frames, about STEPS_PER_CALL rod-steps each; a tail of steps after the last frame at the end
    frames_per_call = max(1, STEPS_PER_CALL // max(1, every * lanes))
    done = 0
    frame = 0
    while done < nsteps:
        n = min(nsteps - done, frames_per_call * every)
        if model.particle == "point":
            frame = advance_points(S, n, every, frame, p, ch, rng, draws, record)
        else:
            frame = advance_lanes(S, n, every, frame, p, ch, int(model.max_retries), rng, draws, record)
        done += n
        if progress is not None:
            progress(done * lanes, nsteps * lanes)
    return Lanes(
        t=np.arange(nframes) * every * model.dt,
        frames=out,
        final_state=np.ascontiguousarray(S[:4].T),
        counters=counters,
    )


def simulate(
    chamber: Chamber,
    model: RodModel,
    duration: float,
    rng: np.random.Generator,
    record_interval: float | None = None,
    initial: np.ndarray | None = None,
    noise: np.ndarray | None = None,
) -> Trajectory:
    """Simulate one rod for ``duration`` seconds and return the recorded frames.

    The one-lane case of :func:`simulate_lanes` (same kernel, same draws).

    Parameters
    ----------
    chamber : Chamber
    model : RodModel            validated here; ``ValueError`` names the bad parameter
    duration : float            s, a whole multiple of ``model.dt``
    rng : numpy.random.Generator   the only source of randomness (initial state and noise)
    record_interval : float     s between frames, a whole multiple of dt (default: dt)
    initial : [x, y, theta, l]  start state; default uniform (random_initial_state)
    noise : (M, 4) array        pre-drawn standard normals instead of ``rng`` (for tests)
    """
    if initial is not None:
        initial = check_initial(chamber, model, initial)[None, :]
    if noise is not None:
        noise = np.asarray(noise, dtype=float)
        if noise.ndim != 2 or noise.shape[1] != 4:
            raise ValueError(f"noise: got shape {noise.shape}, allowed: (M, 4) standard normals")
        noise = noise[None]
    return simulate_lanes(chamber, model, duration, rng, 1, record_interval, initial, noise).lane(0)


def step_once(chamber: Chamber, model: RodModel, state, z) -> tuple[np.ndarray, int]:
    """One attempt from ``state`` with standard normals ``z`` (4,), via the kernel: (new state, status)."""
    kind, walls, radius, convex = chamber.kernel_args()
    x0, y0, th0, l0 = (float(v) for v in state)
    x, y, th, l, _, _, status, _ = attempt(
        x0,
        y0,
        th0,
        l0,
        math.cos(th0),
        math.sin(th0),
        *[float(v) for v in z],
        model.kernel_params(),
        kind,
        walls,
        radius,
        convex,
    )
    return np.array([x, y, th, l]), int(status)
