"""Corner stays: detection of trapping events in a sampled trajectory.

Sec. "Corner trapping and escape": the trapping time tau is how long the head
stays in a corner region (within d_c of a concave corner).  What ends a stay is
not stated (docs/model.md).  Two rules:

``any_exit``   a stay ends at the first sampled frame with the head outside the
               corner region.
``min_exit``   a stay ends only at an exit that lasts at least ``min_exit_s`` (to EXIT_TOL_S);
               shorter excursions followed by a return to the *same* corner are
               part of the stay (the paper's d_c is chosen so that "brief loss of
               contact" still counts as interaction with the corner).

tau = t[first frame of the ending exit] - t[first frame inside], so tau is a
whole number of sampling intervals.  A stay still running at the end of the record is
right-censored: it is kept apart (``Stays.right_tau``, the lower bound t[last frame] - t[first frame
inside] + one sampling interval, the duration it would be given had the head left at the next frame)
and enters <tau> and the tail fit as a censored observation (replicate.fits.survival).  A
stay already running at the first frame (left-censored: its start is unknown) is dropped and counted.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

END_RULES = ("any_exit", "min_exit")

#: An exit is "shorter than min_exit_s" when it is shorter by more than this (s).  Exit lengths are
#: whole numbers of sampling intervals computed as differences of sample times, so an exit of exactly
#: min_exit_s came out either side of it by rounding (measured: 2.5 - 1.5000000000000002 < 1.0); the
#: rule is then exact: a minimum exit m merges the exits of k samples with k sample intervals < m.
EXIT_TOL_S = 1e-9


@dataclass
class Stays:
    """Corner stays of one trajectory: index arrays into the sampled frames."""

    start: np.ndarray  # first frame inside
    end: np.ndarray  # first frame of the exit that ends the stay (exclusive end)
    corner: np.ndarray  # corner index (into chamber.corners)
    tau: np.ndarray  # s
    censored: int  # stays that touch the start or the end of the record (not in tau)
    right_tau: np.ndarray = None  # s: lower bounds of the stays still running at the record's end
    right_corner: np.ndarray = None  # their corners

    def __post_init__(self):
        if self.right_tau is None:
            self.right_tau = np.zeros(0)
        if self.right_corner is None:
            self.right_corner = np.zeros(0, int)

    def __len__(self) -> int:
        return len(self.tau)


def corner_stays(t: np.ndarray, corner: np.ndarray, rule: str = "any_exit", min_exit_s: float = 0.0) -> Stays:
    """Find the corner stays in a sampled record.

    t       (F,) sample times (s), increasing
    corner  (F,) corner index of the head, -1 when the head is in no corner region
    """
    if rule not in END_RULES:
        raise ValueError(f"corner stay end rule: got {rule!r}, allowed: {END_RULES}")
    if not (np.isfinite(min_exit_s) and min_exit_s >= 0):
        raise ValueError(f"min_exit_s: got {min_exit_s!r}, allowed: a time >= 0 s")
    t = np.asarray(t, dtype=float)
    corner = np.asarray(corner)
    F = len(corner)
    empty = Stays(np.zeros(0, int), np.zeros(0, int), np.zeros(0, int), np.zeros(0), 0)
    if F == 0:
        return empty
    # runs of constant corner label
    change = np.flatnonzero(np.diff(corner) != 0) + 1
    rs = np.concatenate([[0], change])
    re = np.concatenate([change, [F]])
    lab = corner[rs]
    n = len(rs)
    # an exit (a run outside every corner) is a bridge when it is short and the head returns to the
    # corner it left: the runs it joins are one stay (min_exit); vectorised, the same arithmetic as a
    # run-by-run merge (tests/test_events_observables.py checks it against one)
    bridge = np.zeros(n, dtype=bool)
    if rule == "min_exit" and n >= 3:
        g = np.arange(1, n - 1)
        short = (
            (lab[g] < 0)
            & (lab[g - 1] >= 0)
            & (lab[g + 1] == lab[g - 1])
            & (t[re[g]] - t[rs[g]] < min_exit_s - EXIT_TOL_S)
        )
        bridge[g[short]] = True
    inside = lab >= 0
    after_bridge = np.concatenate([[False], bridge[:-1]])
    before_bridge = np.concatenate([bridge[1:], [False]])
    first = np.flatnonzero(inside & ~after_bridge)  # the first run of each stay
    last = np.flatnonzero(inside & ~before_bridge)  # its last run
    st, en = rs[first], re[last]
    cut = (st == 0) | (en >= F)
    censored = int(cut.sum())
    right = (st > 0) & (en >= F)  # running at the end: a lower bound on tau
    step = t[1] - t[0] if F > 1 else 0.0
    right_tau, right_corner = t[F - 1] - t[st[right]] + step, lab[first][right]
    if cut.all():
        return Stays(empty.start, empty.end, empty.corner, empty.tau, censored, right_tau, right_corner)
    st, en = st[~cut], en[~cut]
    return Stays(st, en, lab[first][~cut], t[en] - t[st], censored, right_tau, right_corner)


def stay_membership(n_frames: int, stays: Stays) -> np.ndarray:
    """Index of the stay each frame belongs to (-1 outside stays): for the psi_c samples inside stays."""
    idx = np.full(n_frames, -1, dtype=np.int64)
    for k, (s, e) in enumerate(zip(stays.start, stays.end)):
        idx[s:e] = k
    return idx


def lane_stays(chamber, run, lanes: int, d_c: float, burn_in: float, every: int = 1) -> tuple:
    """(tau, rod, censored tau, censored rod) of every lane of ``run`` (replicate.dynamics.simulate_lanes): the
    head within ``d_c`` of a vertex (Sec. IV B), any exit ending a stay (:func:`corner_stays`), the frames after
    ``burn_in`` sampled every ``every``-th one.  The coarse-step scan's reading of its runs (replicate.coarse_step)."""
    out = ([], [], [], [])
    for i in range(lanes):
        tr = run.lane(i)
        keep = tr.t >= burn_in
        t, h = tr.t[keep][::every], tr.head[keep][::every]
        d = np.linalg.norm(h[:, None, :] - chamber.vertices[None, :, :], axis=-1)
        corner = np.where(d.min(axis=1) < d_c, d.argmin(axis=1), -1)
        s = corner_stays(t, corner, "any_exit")
        out[0].append(s.tau)
        out[1].append(np.full(len(s.tau), i))
        out[2].append(s.right_tau)
        out[3].append(np.full(len(s.right_tau), i))
    return tuple(np.concatenate(x) for x in out)
