"""Target corner_angle (issue 14): the chambers, the vertex start, the plan, the pinning geometry and
the scorecard's "beyond the paper" rows."""
import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from replicate import checker, config, dynamics, geometry, paper, plan, scorecard, trapping
from replicate.figures import corner_angle

ROOT = Path(__file__).resolve().parents[1]
BASE = yaml.safe_load((ROOT / "config.yaml").read_text())


@pytest.mark.parametrize("n", [3, 4, 5, 6, 8, 12])
def test_regular_polygons_have_the_angles_and_side_asked_for(n):
    ch = geometry.polygon(geometry.regular_vertices(n, 40.0))
    assert ch.convex and len(ch.corners) == n
    np.testing.assert_allclose(np.degrees(geometry.interior_angles(ch)), corner_angle.alpha_deg(n), atol=1e-9)
    sides = np.hypot(*(np.roll(ch.vertices, -1, 0) - ch.vertices).T)
    np.testing.assert_allclose(sides, 40.0, rtol=1e-12)


def test_regular_polygon_refusals():
    with pytest.raises(ValueError, match=r"got n = 2 sides, allowed: an integer >= 3"):
        geometry.regular_vertices(2, 40.0)
    with pytest.raises(ValueError, match=r"side: got -1"):
        geometry.regular_vertices(5, -1)


@pytest.mark.parametrize("n", [3, 4, 12])
def test_vertex_start_puts_the_head_at_the_vertex_on_the_bisector(n):
    ch = geometry.polygon(geometry.regular_vertices(n, 40.0))
    m = dynamics.RodModel.from_peclet(13.0)
    x, y, th, l = dynamics.vertex_state(ch, m)
    head = np.array([x, y]) + 0.5 * l * np.array([math.cos(th), math.sin(th)])
    v = ch.vertices[ch.corners[0]]
    assert np.hypot(*(head - v)) == pytest.approx(1e-6, rel=1e-6)
    # pointing at the vertex along the bisector: equal angles to both walls
    a, b = ch.vertices[(ch.corners[0] - 1) % n] - v, ch.vertices[(ch.corners[0] + 1) % n] - v
    back = -np.array([math.cos(th), math.sin(th)])
    ang = [math.acos(np.dot(back, w) / np.linalg.norm(w)) for w in (a, b)]
    assert (
        ang[0]
        == pytest.approx(ang[1], abs=1e-12)
        == pytest.approx(math.radians(corner_angle.alpha_deg(n)) / 2, abs=1e-12)
    )
    assert l == m.l_r
    assert dynamics.start_states(ch, m, "vertex", 3).shape == (3, 4)
    assert dynamics.start_states(ch, m, None, 3) is None


def test_vertex_start_refusals():
    m = dynamics.RodModel.from_peclet(13.0)
    with pytest.raises(ValueError, match=r"start: got 'corner', allowed: \('uniform', 'vertex'\)"):
        dynamics.start_states(geometry.square(40.0), m, "corner", 2)
    with pytest.raises(ValueError, match=r"needs a chamber with a concave corner"):
        dynamics.vertex_state(geometry.circle(20.0), m)


def _plan():
    return plan.plan(checker.load(copy.deepcopy(BASE)))


def test_plan_reuses_the_square_runs_and_keeps_vertex_starts_apart():
    p = _plan()
    r = p.roles["corner_angle"]
    sides, pes = BASE["targets"]["corner_angle"]["sides"], BASE["targets"]["corner_angle"]["Pe"]
    assert len(r["angles"]) == len(sides) * len(pes)
    at90 = [r["angles"][k * len(sides) + sides.index(4)] for k in range(len(pes))]
    assert at90[pes.index(13.0)] == "square_pe13"  # the main run, not a copy
    assert all(not e.startswith("ngon4") for e in at90)
    f_dt = BASE["targets"]["corner_angle"]["noise"]["D_t_factors"]
    assert r["noise_dt"][f_dt.index(1.0)] == "square_pe13"
    for e in r["vertex_dt0"] + r["vertex_dt1"]:
        assert p.experiments[e]["start"] == "vertex"
    # a vertex start at the main run's physics is still its own run
    assert r["vertex_dt1"][sides.index(4)] != "square_pe13"
    zero = p.experiments[r["noise_dt"][f_dt.index(0.0)]]["model"]
    assert zero["D_t"] == 0.0 and zero["D_r"] == pytest.approx(1.74 / (13 * 15.0))
    g = BASE["targets"]["corner_angle"]["noise"]["D_r_factors"]
    dr4 = p.experiments[r["noise_dr"][g.index(4.0)]]["model"]
    assert dr4["D_r"] == pytest.approx(4 * 1.74 / (13 * 15.0)) and dr4["D_t"] == pytest.approx(1.74 * 15.0 / 52)


def test_durations_must_match_the_pe_list():
    cfg = copy.deepcopy(BASE)
    cfg["targets"]["corner_angle"]["shard_duration_s"] = [1000.0]
    n_pe = len(cfg["targets"]["corner_angle"]["Pe"])
    with pytest.raises(
        config.ConfigError,
        match=rf"targets.corner_angle.shard_duration_s: got 1 durations, allowed: one per Pe \({n_pe}\)",
    ):
        plan.plan(checker.load(cfg))


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda t: t.__setitem__("sides", [2, 4]),
            r"config key targets.corner_angle.sides.0: got 2, allowed: a number >= 3",
        ),
        (
            lambda t: t.__setitem__("square_chamber", "square30"),
            r"targets.corner_angle.square_chamber: got 'square30', allowed: one of chambers: ",
        ),
    ],
)
def test_bad_corner_angle_settings_are_named(edit, message):
    cfg = copy.deepcopy(BASE)
    edit(cfg["targets"]["corner_angle"])
    with pytest.raises(config.ConfigError, match=message):
        plan.plan(checker.load(cfg))


@pytest.mark.parametrize("edit", [lambda c: c["targets"]["corner_angle"].__setitem__("side_mm", 30.0),
                                  lambda c: c["targets"]["corner_angle"].__setitem__("square_chamber", "circle20"),
                                  lambda c: c["chambers"]["square40"].__setitem__("size_mm", 30.0)])
def test_a_square_chamber_that_is_not_the_40_mm_square_is_not_reused(edit):
    """n = 4 reuses the main runs only when square_chamber is the square of side side_mm; else it
    gets a square of its own of side side_mm (a user who resizes the paper's square changes no angle)."""
    cfg = copy.deepcopy(BASE)
    edit(cfg)
    p = plan.plan(checker.load(cfg))
    t = cfg["targets"]["corner_angle"]
    name = p.roles["corner_angle"]["angles"][t["sides"].index(4) + len(t["sides"]) * t["Pe"].index(13.0)]
    assert name == "ngon4_pe13"
    ch = geometry.from_spec(p.experiments[name]["chamber"])
    np.testing.assert_allclose(np.hypot(*(np.roll(ch.vertices, -1, 0) - ch.vertices).T), t["side_mm"], rtol=1e-12)


def _vertex_run(n, D_t, lanes, duration, seed):
    ch = geometry.square(40.0) if n == 4 else geometry.polygon(geometry.regular_vertices(n, 40.0))
    m = dynamics.RodModel.from_peclet(13.0, D_t=D_t)
    run = dynamics.simulate_lanes(ch, m, duration, np.random.default_rng(seed), lanes, record_interval=0.1,
                                  initial=dynamics.start_states(ch, m, "vertex", lanes))
    rods = [run.lane(i) for i in range(lanes)]
    fr = [{"t": r.t, "centre": r.centre, "theta": r.theta, "length": r.length} for r in rods]
    return trapping.first_exits(fr, ch.vertices[ch.corners[0]], 3.0)


def test_a_60_degree_corner_holds_a_rod_without_translational_noise():
    """alpha < 90 deg: every heading the tail allows pushes the head into the vertex (module
    docstring), so with D_t = 0 no rod leaves; with the default D_t they all do, quickly."""
    first, still = _vertex_run(3, 0.0, 8, 60.0, 5)
    assert np.all(np.isnan(first)) and still[-1] == 1.0
    first, _ = _vertex_run(3, None, 8, 300.0, 5)
    assert np.all(np.isfinite(first))


def test_a_150_degree_corner_lets_rotation_alone_free_the_rod():
    first, still = _vertex_run(12, 0.0, 8, 120.0, 6)
    assert np.all(np.isfinite(first)) and still[-1] == 0.0


def test_point_particle_reference_is_the_exact_law():
    D_r = 1.74 / (13 * 15.0)
    mean, decay = corner_angle.point_pinning(math.pi / 2, D_r)
    w = math.pi / 2
    assert mean == pytest.approx(w * w / (12 * D_r), rel=1e-12)
    assert decay == pytest.approx(w * w / (math.pi**2 * D_r), rel=1e-12)


def test_beyond_rows_carry_our_value_and_say_why_where_there_is_none():
    doc = paper.load()
    beyond = doc["beyond"]
    assert beyond and all(b["target"] in ("corner_angle", "corner_escapes") for b in beyond)
    ids = [c["id"] for c in doc["claims"] + doc["context"] + beyond]
    assert len(ids) == len(set(ids))
    first, second = beyond[0], beyond[1]
    metrics = {
        "corner_angle": {
            "metrics": {
                first["metric"]: {"value": 57.3, "ci_low": 52.6, "ci_high": 63.0, "n": 509, "method": "bootstrap"},
                second["metric"]: {
                    "value": None,
                    "ci_low": None,
                    "ci_high": None,
                    "n": 0,
                    "method": "not measurable: no completed stay",
                },
            }
        }
    }
    rows = scorecard.beyond_rows(beyond[:3], metrics)
    assert rows[0]["value"] == 57.3 and rows[0]["why"] == ""
    assert rows[1]["value"] is None and rows[1]["why"] == "not measurable: no completed stay"
    assert rows[2]["why"] == f"metric {beyond[2]['metric']} not measured for corner_angle"
    md = scorecard.to_markdown([], None, None, rows)
    assert scorecard.BEYOND_HEADER in md and "| 57.3 | [52.6, 63] | 509 |" in md


def test_every_beyond_row_names_a_metric_the_target_writes():
    """The ids in paper_values.yaml's beyond section are metrics corner_angle.measure and
    corner_escapes.measure write (by name, from the config's angles, Pe, factors and rules)."""
    import re

    from replicate.figures import corner_escapes

    t = BASE["targets"]["corner_angle"]
    alphas = {f"{corner_angle.alpha_deg(n):g}" for n in t["sides"]}
    apexes = {f"{a:g}" for a in t["apex_angles_deg"]}
    pes = {f"{pe:g}" for pe in t["Pe"]}
    tags = {tag for tag, _ in corner_escapes.rules(BASE["targets"]["corner_escapes"])}
    per_angle = ("mean_tau|tau_b|psi_c_sd|corner_fraction|trapped_share|arrival_in_cone_share|trapped_share_in_cone|"
                 "trapped_share_out_cone|arrival_explained")
    seen = set()
    for b in paper.load()["beyond"]:
        name = b["metric"]
        if b["target"] == "corner_escapes":
            m = re.fullmatch(r"escape_(rate|mean)_(.+)_dt0", name)
            assert name == "escape_mean_default_Dt" or (m and m.group(2) in tags), b
            seen.add("escapes")
            continue
        m = re.fullmatch(rf"({per_angle})_(a|apex)([\d.]+)_Pe([\d.]+)", name)
        if m:
            assert m.group(3) in (alphas if m.group(2) == "a" else apexes) and m.group(4) in pes, b
            assert not (m.group(1) == "corner_fraction" and m.group(2) == "apex"), b  # the apex's is not measured
            seen.add(m.group(2))
            continue
        m = re.fullmatch(r"transition_width_Pe([\d.]+)", name)
        if m:
            assert m.group(1) in pes, b
            continue
        m = re.fullmatch(r"(mean_tau|tau_b)_D_(t|r)([\d.]+)x", name)
        if m:
            f = t["noise"]["D_t_factors" if m.group(2) == "t" else "D_r_factors"]
            assert float(m.group(3)) in f, b
            continue
        m = re.fullmatch(r"(left_share|first_exit|vertex_heading_D_over_D_r)_a(\d+)_(Dt0|Dt1x)", name)
        assert m and m.group(2) in alphas, b
    assert seen == {"a", "apex", "escapes"}


def test_report_text_shows_angle_brackets_as_text(tmp_path):
    """Markdown passes raw HTML through: "<tau>" in a caption or a beyond row would vanish as an
    unknown tag in the corners report unless escaped (it did, before reports.caption)."""
    from replicate import reports

    assert "&lt;tau&gt;" in reports.caption("corner_angle") and "<tau>" not in reports.caption("corner_angle")
    rows = [
        {
            "id": "B_x",
            "description": "<tau> at 60 deg",
            "value": 1.0,
            "ci_low": 0.9,
            "ci_high": 1.1,
            "n": 5,
            "unit": "s",
            "why": "",
            "target": "corner_angle",
        }
    ]
    (tmp_path / "scorecard.md").write_text(scorecard.to_markdown([], None, None, rows))
    md = reports.beyond_markdown(tmp_path)
    assert "&lt;tau&gt; at 60 deg" in md and "<tau>" not in md
