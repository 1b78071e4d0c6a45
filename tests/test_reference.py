"""The numba kernel against the plain reference in tests/naive.py on the same draws."""
import numpy as np
import pytest
from naive import PlainChamber, naive_run, naive_try
from tolerances import REFERENCE_TOL

from replicate import dynamics, geometry

SQ = geometry.square(40.0)
BIG = geometry.square(400.0)
LSH = geometry.l_shape(40.0)
CIRC = geometry.circle(20.0)
#: convex polygons with other wall counts than four: the kernel's fast route with a run-time count
HEX = geometry.polygon(geometry.regular_vertices(6, 25.0))
TRI = geometry.polygon(geometry.regular_vertices(3, 40.0))


def rod(head, th, l=15.0):
    return [head[0] - 0.5 * l * np.cos(th), head[1] - 0.5 * l * np.sin(th), th, l]


def at_wall(chamber, k, inset, turn):
    """A rod whose head is ``inset`` mm inside the middle of wall k, heading ``turn`` rad off its outward normal."""
    a, b = chamber.vertices[k], chamber.vertices[(k + 1) % len(chamber.vertices)]
    t = (b - a) / np.linalg.norm(b - a)
    n = np.array([t[1], -t[0]])  # outward for counter-clockwise vertices
    return rod(0.5 * (a + b) - inset * n, np.arctan2(n[1], n[0]) + turn)


#: name -> (chamber, initial state, model overrides)
CASES = {
    "free_space": (BIG, [200.0, 200.0, 0.3, 15.0], {}),
    "flat_wall": (SQ, rod((20.0, 0.05), -np.pi / 2 + 0.4), {}),
    "grazing": (SQ, rod((20.0, 0.001), -np.pi / 2 + 1.5), {}),
    "concave_corner": (SQ, rod((39.9, 0.1), -np.pi / 4), {}),
    "convex_corner": (LSH, rod((19.95, 19.9), np.pi / 4), {}),
    # the body just inside the L-shape's notch (the reflex vertex (20, 20)), its ends far from any wall
    "body_at_convex_corner": (LSH, [19.96, 19.96, -np.pi / 4, 15.0], {}),
    "circle_wall": (CIRC, rod((0.0, -19.95), -np.pi / 2 + 0.6), {}),
    "hexagon_wall": (HEX, at_wall(HEX, 2, 0.05, 0.4), {}),
    # the head near the triangle's vertex 1 (40, 0) (60 degrees), pointing into the corner (its
    # outward bisector is at -30 degrees) and a little down, onto the bottom wall
    "triangle_corner": (TRI, rod(TRI.vertices[1] + [-0.3, 0.1], np.deg2rad(-40.0)), {}),
    "tail_rejection": (SQ, rod((20.0, 15.0 + 0.002), np.pi / 2), {"D_r": 2.0}),
    "length_bounds": (SQ, [20.0, 20.0, 0.1, 22.4], {"D_l": 50.0}),
    "length_follow": (SQ, rod((39.0, 1.0), -0.7, 20.0), {"D_l": 3.6, "dt_follows_length": True}),
}


#: every head-sliding realisation under both readings of what a wall hit removes, the literal one
#: with either corner normal; the two that use the linearised correction also with its single-correction
#: realisation ("+single", model.head_rule_realisation, issue 36)
_WALLS = ("excess", "zero_normal/vertex", "zero_normal/per_wall")
RULES = [f"{sl}/{w}" for w in _WALLS for sl in dynamics.SLIDING] + [
    f"{sl}/{w}+single" for w in _WALLS for sl in ("slide_excess", "slide_all")
]


def _model(over, rule):
    rule, *single = rule.split("+")
    sliding, wall_rule, *corner = rule.split("/")
    kw = dict(
        D_r=1.74 / (13 * 15), dt=0.01, sliding=sliding, wall_rule=wall_rule, corner_normal=(corner or ["vertex"])[0],
        head_rule_realisation="single_correction" if single else "exact",
    )
    kw.update(over)
    return dynamics.RodModel.from_peclet(13.0).with_(**kw)


@pytest.mark.parametrize("sliding", RULES)
@pytest.mark.parametrize("case", list(CASES))
def test_single_tries_match(case, sliding):
    chamber, init, over = CASES[case]
    m = _model(over, sliding)
    plain = PlainChamber(chamber)
    rng = np.random.default_rng(7)
    statuses = set()
    for z in rng.standard_normal((300, 4)) * 3.0:  # large draws to reach walls from every case
        got, st_k = dynamics.step_once(chamber, m, init, z)
        want, st_n = naive_try(plain, m, init, z)
        assert st_k == st_n
        np.testing.assert_allclose(got, want, rtol=0, atol=REFERENCE_TOL)
        statuses.add(st_k)
    if case in (
        "flat_wall",
        "concave_corner",
        "convex_corner",
        "circle_wall",
        "grazing",
        "hexagon_wall",
        "triangle_corner",
    ):
        assert 1 in statuses, "the case must exercise the head rule"
    if case == "tail_rejection":
        assert -1 in statuses, "the case must exercise the tail rule"
    if case == "body_at_convex_corner":
        assert -2 in statuses and 0 in statuses, "the case must exercise the body rule"


@pytest.mark.parametrize("sliding", RULES)
@pytest.mark.parametrize("case", list(CASES))
def test_runs_match(case, sliding):
    """Whole runs, with redraws and the far-from-wall shortcut of the kernel, step by step."""
    chamber, init, over = CASES[case]
    m = _model(over, sliding).with_(max_retries=20)
    n = 400
    noise = np.random.default_rng(11).standard_normal((n * 25, 4))
    tr = dynamics.simulate(chamber, m, n * m.dt, np.random.default_rng(0), initial=init, noise=noise)
    got = np.column_stack([tr.centre, tr.theta, tr.length])
    # each step of the kernel's run re-done by the reference from the kernel's state before it
    states, _ = naive_run(PlainChamber(chamber), m, init, noise, n, restart_from=got[:-1])
    np.testing.assert_allclose(got[1:], np.array(states), rtol=0, atol=REFERENCE_TOL)
    lo, hi = m.bounds
    if case == "length_bounds":
        assert np.isclose(tr.length, hi, atol=0.5).any() and (tr.length <= hi).all()
    if case == "tail_rejection":
        assert tr.counters["tail_rejections"] > 0
    if case == "body_at_convex_corner":
        assert tr.counters["body_rejections"] > 0


@pytest.mark.parametrize("sliding", RULES)
@pytest.mark.parametrize("case", list(CASES))
def test_lanes_match_reference_lane_by_lane(case, sliding):
    """The lane kernel (several rods per call, vectorised free step) against the reference, lane by lane.

    Each lane has its own rows of pre-drawn normals; lanes start from the case's state
    and two perturbations of it, so that in one step some lanes take the free step and
    others the full step (head rule, tail redraws).
    """
    chamber, init, over = CASES[case]
    m = _model(over, sliding).with_(max_retries=20)
    n, L = 300, 6
    rng = np.random.default_rng(5)
    inits = np.array([init] * L, dtype=float)
    inits[1::3, 2] += 0.05  # other orientations: some lanes leave the wall, others hit it
    inits[2::3, 2] -= 0.05
    inits = np.array([s if geometry_ok(chamber, s) else init for s in inits])
    noise = rng.standard_normal((L, n * 25, 4))
    lanes = dynamics.simulate_lanes(chamber, m, n * m.dt, np.random.default_rng(0), L, initial=inits, noise=noise)
    contact = 0
    for i in range(L):
        tr = lanes.lane(i)
        got = np.column_stack([tr.centre, tr.theta, tr.length])
        states, _ = naive_run(PlainChamber(chamber), m, inits[i], noise[i], n, restart_from=got[:-1])
        np.testing.assert_allclose(got[1:], np.array(states), rtol=0, atol=REFERENCE_TOL)
        contact += tr.counters["contact_steps"]
    if case in ("flat_wall", "concave_corner", "circle_wall", "grazing", "hexagon_wall", "triangle_corner"):
        assert contact > 0, "the case must exercise the head rule"


def geometry_ok(chamber, s):
    e = np.array([np.cos(s[2]), np.sin(s[2])])
    ends = np.array([s[:2] + 0.5 * s[3] * e, s[:2] - 0.5 * s[3] * e])
    return bool(np.all(chamber.contains(ends)))


def test_a_borrowed_view_is_the_array_without_its_reference_count():
    """dynamics.lanes.borrowed (the kernel's views of its own arguments): the same memory, shape and
    strides, so reads and writes go to the array itself."""
    from numba import njit

    @njit
    def probe(a):
        v = dynamics.lanes.borrowed(a)
        v[1, 2] = -1.0
        return v.sum(), v.shape[0], v.shape[1], v[2, 0]

    a = np.arange(12.0).reshape(3, 4)
    total, rows, cols, x = probe(a)
    assert (rows, cols) == (3, 4) and x == 8.0
    assert a[1, 2] == -1.0 and total == a.sum()


def test_corner_normals_differ_at_a_corner_only():
    """corner_normal acts where the head is beyond two walls (the square's corner, the triangle's) and
    nowhere else: on a flat wall and on the circle the two readings are the same computation."""
    rng = np.random.default_rng(3)
    draws = rng.standard_normal((300, 4)) * 3.0
    for case, differs in (
        ("concave_corner", True),
        ("triangle_corner", True),
        ("flat_wall", False),
        ("circle_wall", False),
        ("hexagon_wall", False),
    ):
        chamber, init, over = CASES[case]
        got = {
            c: np.array(
                [dynamics.step_once(chamber, _model(over, f"slide_excess/zero_normal/{c}"), init, z)[0] for z in draws]
            )
            for c in dynamics.CORNER_NORMALS
        }
        gap = np.abs(got["vertex"] - got["per_wall"]).max()
        assert (gap > 1e-6) == differs, f"{case}: the corner normals differ by {gap:.2e}"


def test_per_wall_stops_the_head_that_pushes_into_both_walls():
    """The square's corner: a head whose motion points out through both walls keeps its place under
    per_wall (the tangent cone's apex), and slides along the bisector's normal under vertex."""
    m = dynamics.RodModel(D_r=0.0, D_t=0.0, dt=0.5, wall_rule="zero_normal", sliding="project")
    init = rod((39.9, 39.95), np.pi / 4)  # head 0.1 and 0.05 mm from the corner (40, 40)'s walls, aimed into it
    h0 = np.array([39.9, 39.95])
    for corner, still in (("per_wall", True), ("vertex", False)):
        new, status = dynamics.step_once(SQ, m.with_(corner_normal=corner), init, np.zeros(4))
        x, y, th, l = new
        head = np.array([x + 0.5 * l * np.cos(th), y + 0.5 * l * np.sin(th)])
        assert status == 1
        assert np.allclose(head, h0, atol=1e-12) == still, f"{corner}: head {head} from {h0}"
