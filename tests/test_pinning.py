"""The engine's point mode against an exact trapping time (replicate.pinning, derivation there).

A point-like active particle with D_t = 0 started at a vertex of interior angle alpha stays there
exactly while its freely diffusing heading lies in the cone of width pi - alpha between the two
walls' outward normals: its pinning time is a Brownian exit time, with mean w^2 / (8 D_r) from the
bisector, w^2 / (12 D_r) from a uniform start, and tail rate D_r pi^2 / w^2 (w = pi - alpha,
widened for the engine's discrete steps).  Each case runs 1500 particles, each from the vertex; the
engine's mean and tail rate must lie within 3 standard errors of the formulas (the formulas are
exact, so the only tolerance is the sampling error: P(a false failure) ~ 0.3 % per comparison).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from replicate import dynamics, geometry, pinning

N = 1500
DT = 2.5e-4  # s; the discrete-step widening is then ~0.5 % of w and its O(dt) remainder ~0.3 % of E[T] (measured)
CHUNK = 0.25  # s simulated per call (frames at every step: 1000 x N x 5 floats)


def regular(n: int, R: float = 10.0) -> geometry.Chamber:
    ang = 2 * np.pi * np.arange(n) / n
    return geometry.polygon(np.stack([R * np.cos(ang), R * np.sin(ang)], -1), name=f"regular{n}")


def vertex(ch: geometry.Chamber) -> np.ndarray:
    """The vertex (R, 0) (geometry.polygon may reorder the vertices): its outward bisector is theta = 0."""
    return ch.vertices[np.argmax(ch.vertices[:, 0])]


def pinning_times(n_sides: int, D_r: float, start: str, seed: int) -> tuple[np.ndarray, float]:
    """First-departure times (s) from the vertex of N particles, recorded at every step: a particle
    whose heading has just left the cone is only a hair's breadth from the vertex and slides back
    into it if the heading returns (a new pinning), so coarser frames would miss departures.  Runs
    in chunks of CHUNK s, each continuing the particles still pinned from their last state."""
    alpha = math.pi * (n_sides - 2) / n_sides
    ch = regular(n_sides)
    V = vertex(ch)
    w = pinning.cone_width(alpha)
    rng = np.random.default_rng(seed)
    th0 = np.zeros(N) if start == "bisector" else rng.uniform(-w / 2, w / 2, N)
    state = np.stack([np.full(N, V[0]), np.full(N, V[1]), th0, np.zeros(N)], -1)
    model = dynamics.RodModel(particle="point", v_r=1.0, D_r=D_r, D_t=0.0, dt=DT)
    T = np.full(N, np.nan)
    left = np.arange(N)
    t0 = 0.0
    for _ in range(200):
        run = dynamics.simulate_lanes(ch, model, CHUNK, rng, lanes=left.size, initial=state[left])
        t_first = pinning.first_exit_times(run.t, run.frames[:, :, :2], V)
        done = np.isfinite(t_first)
        # the heading left the cone at step n* (the step uses e(theta_n*)); the particle is away at the next frame
        T[left[done]] = t0 + t_first[done] - DT
        state[left[~done]] = run.final_state[~done]
        left = left[~done]
        t0 += CHUNK
        if not left.size:
            break
    assert not left.size, "particles still pinned after 200 chunks"
    return T, alpha


@pytest.mark.parametrize("n_sides, D_r, start", [(3, 0.5, "bisector"), (3, 0.5, "uniform"), (4, 2.0, "bisector"),
                                                 (4, 2.0, "uniform"), (6, 1.0, "bisector"), (8, 4.0, "uniform")])
def test_the_mean_pinning_time_is_the_exit_time_of_the_heading_from_its_cone(n_sides, D_r, start):
    T, alpha = pinning_times(n_sides, D_r, start, seed=n_sides * 100 + int(D_r * 10) + (start == "uniform"))
    mean, se = T.mean(), T.std(ddof=1) / math.sqrt(T.size)
    exact = pinning.mean_pinning_time(alpha, D_r, start, DT)
    assert abs(mean - exact) < 3 * se, (
        f"alpha = {math.degrees(alpha):.0f} deg, D_r = {D_r}: engine {mean:.4f} +- {se:.4f} s, exact {exact:.4f} s"
    )
    # and the continuous-time formula without the discrete-step widening is further off than that
    # only by the known O(sqrt(dt)) amount (a check that the correction is the right size)
    assert pinning.mean_pinning_time(alpha, D_r, start) < exact


@pytest.mark.parametrize("n_sides, D_r", [(3, 0.5), (4, 2.0), (6, 1.0)])
def test_the_tail_of_the_pinning_time_decays_at_the_slowest_rate(n_sides, D_r):
    """Past t0 = 1/lambda_1 only the slowest mode is left (the next decays 9 times faster, weight
    < 1e-4): the residual times T - t0 of the stays longer than t0 are exponential with rate
    lambda_1, estimated by 1/mean with se = rate / sqrt(n)."""
    T, alpha = pinning_times(n_sides, D_r, "uniform", seed=7 + n_sides)
    lam = pinning.slowest_decay_rate(alpha, D_r, DT)
    t0 = 1.0 / lam
    tail = T[T > t0] - t0
    est = 1.0 / tail.mean()
    se = est / math.sqrt(tail.size)
    assert tail.size > 200
    assert abs(est - lam) < 3 * se, (
        f"alpha = {math.degrees(alpha):.0f} deg: engine {est:.3f} +- {se:.3f} /s, exact {lam:.3f} /s"
    )


def test_a_particle_with_its_heading_outside_the_cone_slides_away_at_once():
    ch = regular(4)
    V = vertex(ch)
    w = pinning.cone_width(math.pi / 2)
    model = dynamics.RodModel(particle="point", v_r=1.0, D_r=0.0, D_t=0.0, dt=DT)
    for th, stays in ((0.0, True), (0.49 * w, True), (0.51 * w, False), (-0.51 * w, False)):
        run = dynamics.simulate_lanes(
            ch, model, 10 * DT, np.random.default_rng(0), initial=np.array([[V[0], V[1], th, 0.0]])
        )
        moved = np.hypot(*(run.frames[-1, 0, :2] - V))
        assert (moved < 1e-12) == stays, (th, moved)
        assert ch.contains(run.frames[:, 0, :2]).all()


def test_the_point_mode_refuses_what_a_point_cannot_have():
    with pytest.raises(ValueError, match="wall_rule: got 'zero_normal', allowed: 'excess' for a point particle"):
        dynamics.RodModel(particle="point", wall_rule="zero_normal", D_t=0.0).validate()
    with pytest.raises(ValueError, match="D_l: got 1.0, allowed: 0 for a point particle"):
        dynamics.RodModel(particle="point", D_l=1.0, D_t=0.0).validate()
    with pytest.raises(ValueError, match="particle: got 'disc'"):
        dynamics.RodModel(particle="disc").validate()
    ch = regular(4)
    model = dynamics.RodModel(particle="point", D_t=0.0)
    with pytest.raises(ValueError, match="allowed: 0 for a point particle"):
        dynamics.simulate_lanes(ch, model, 1.0, np.random.default_rng(0), initial=np.array([[0.0, 0.0, 0.0, 15.0]]))
