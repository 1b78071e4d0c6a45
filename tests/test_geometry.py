"""Chambers as data: inside test, nearest wall, perimeter coordinate, corners, regions."""
import numpy as np
import pytest

from replicate import geometry
from replicate.shapes import polygon as polygon_shape
from replicate.walls import body_crosses_wall, reflex_clearance

SQ = geometry.square(40.0)
L = geometry.l_shape(40.0)
C = geometry.circle(20.0)


def test_square_facts():
    assert SQ.area == pytest.approx(1600)
    assert SQ.perimeter == pytest.approx(160)
    assert list(SQ.corners) == [0, 1, 2, 3] and SQ.convex
    np.testing.assert_allclose(SQ.vertices[0], [0, 0])


def test_vertex_zero_is_bottom_left_whatever_the_input_order():
    sq = geometry.polygon([(40, 40), (0, 40), (0, 0), (40, 0)])
    np.testing.assert_allclose(sq.vertices[0], [0, 0])


def test_lshape_corners():
    assert not L.convex
    # five concave (trapping) corners; the reflex vertex (20, 20) is not one
    assert len(L.corners) == 5
    assert not any(np.allclose(L.vertices[k], [20, 20]) for k in L.corners)
    assert L.area == pytest.approx(1600 - 400)
    assert [tuple(L.vertices[k]) for k in L.reflex] == [(20.0, 20.0)] and len(SQ.reflex) == 0


def test_body_crossing_at_the_notch():
    """A rod whose body passes the L-shape's notch on the outside is cut; one just inside, or with
    its head resting on a wall, is not; convex chambers never cut a body."""
    tail, head = (
        np.array([[14.0, 25.0], [15.0, 26.0], [10.0, 10.0]]),
        np.array([[25.0, 14.0], [26.0, 15.0], [40.0, 10.0]]),
    )
    depth = L.body_depth(tail, head)
    # the first passes (19.5, 19.5), inside; the second (20.5, 20.5), beyond the corner; the third has its head on x =
    # 40
    assert depth[0] == 0.0 and depth[1] > 0.3 and depth[2] == 0.0
    assert depth[1] == pytest.approx(np.sqrt(2) / 2, abs=1e-9)  # distance of (20, 20) from the line x + y = 41
    kind, walls, radius, convex = L.kernel_args()
    for (t, h), d in zip(zip(tail, head), depth):
        assert body_crosses_wall(t[0], t[1], h[0], h[1], walls) == (d > 0)
    assert reflex_clearance(14.0, 25.0, 25.0, 14.0, walls) == pytest.approx(np.hypot(0.5, 0.5))
    assert (SQ.body_depth(tail, head) == 0).all()


def test_inside_and_nearest_wall():
    p = np.array([[1.0, 20.0], [39.0, 5.0], [41.0, 5.0], [30.0, 30.0]])
    assert list(SQ.contains(p)) == [True, True, False, True]
    assert list(L.contains(p)) == [True, True, False, False]
    k, d, n = SQ.nearest_wall(p[:2])
    np.testing.assert_allclose(d, [1.0, 1.0])
    np.testing.assert_allclose(n, [[-1, 0], [1, 0]])
    np.testing.assert_allclose(SQ.signed_distance(p), [-1, -1, 1, -10])
    assert C.signed_distance(np.array([[0.0, 0.0]]))[0] == pytest.approx(-20)
    k, d, n = C.nearest_wall(np.array([[0.0, -19.0]]))
    np.testing.assert_allclose(n, [[0, -1]], atol=1e-15)


def test_perimeter_coordinate_ccw_from_bottom_left():
    p = np.array([[10.0, 0.5], [39.5, 10.0], [30.0, 39.9], [0.1, 10.0]])
    np.testing.assert_allclose(SQ.perimeter_coordinate(p), [10, 50, 90, 150])
    assert C.perimeter_coordinate(np.array([[-1.0, -1.0]]))[0] == pytest.approx(0.0, abs=1e-12)


def test_regions_and_areas():
    d_c = 3.0
    p = np.array([[1.0, 1.0], [20.0, 1.0], [20.0, 20.0], [39.0, 39.5], [20.0, 2.2]])
    reg, corner = SQ.region(p, d_c)
    assert list(reg) == [
        geometry.REGION_CORNER,
        geometry.REGION_BOUNDARY,
        geometry.REGION_CENTRE,
        geometry.REGION_CORNER,
        geometry.REGION_CENTRE,
    ]
    assert corner[0] == 0 and corner[3] == 2 and corner[1] == -1
    a = SQ.region_areas(d_c, resolution=0.02)
    d_b = d_c / np.sqrt(2)
    corner_area = 4 * np.pi * d_c**2 / 4
    # strips of width d_b along the 4 sides minus what the quarter discs cover
    quarter_strip_overlap = 2 * (d_b * np.sqrt(d_c**2 - d_b**2) / 2 + d_c**2 / 2 * np.arcsin(d_b / d_c)) - d_b**2
    boundary_area = 4 * d_b * 40 - 4 * d_b**2 - 4 * (quarter_strip_overlap)
    assert a[2] == pytest.approx(corner_area, rel=5e-3)
    assert a[1] == pytest.approx(boundary_area, rel=5e-3)
    assert a.sum() == pytest.approx(1600, rel=1e-3)


def test_region_areas_are_exact_where_they_can_be_and_the_grid_error_is_stated():
    """The 30 mm square's boundary strip is 208.28 mm^2 (d_c = 3 mm); the grid at its default
    0.05 mm makes it 1.05 % too small, which is why squares and circles use the closed form."""
    sq = geometry.square(30.0)
    exact = sq.region_areas(3.0)
    assert exact[1] == pytest.approx(208.28, abs=0.01) and exact.sum() == pytest.approx(900.0)
    grid = sq._region_areas(3.0, 0.05)
    assert (grid[1] - exact[1]) / exact[1] == pytest.approx(-0.0105, abs=0.001)
    fine = sq._region_areas(3.0, 0.01)
    assert np.allclose(fine, exact, rtol=3e-3)
    c = geometry.circle(20.0)
    a = c.region_areas(3.0)
    assert a[2] == 0 and a[1] == pytest.approx(np.pi * (400 - (20 - 3 / np.sqrt(2)) ** 2))
    assert np.allclose(c._region_areas(3.0, 0.02), a, rtol=5e-3)
    assert geometry.l_shape(40.0).exact_region_areas(3.0) is None  # not a rectangle: counted on the grid


@pytest.mark.parametrize("n, resolution, rtol", [(3, 0.02, 4e-3), (5, 0.02, 3e-3), (8, 0.05, 6e-3)])
def test_convex_polygon_region_areas_in_closed_form_agree_with_the_grid(n, resolution, rtol):
    """Regular polygons (target corner_angle): the closed form of shapes.polygon.convex_region_areas against
    the grid count, within the grid's error (O(resolution / region width), as the square above)."""
    ch = geometry.polygon(geometry.regular_vertices(n, 40.0))
    exact = ch.exact_region_areas(3.0)
    assert exact is not None and exact.sum() == pytest.approx(ch.area, rel=1e-12)
    assert exact[2] == pytest.approx(n * np.pi * (n - 2) / n * 9.0 / 2, rel=1e-12)  # n sectors of angle alpha
    assert np.allclose(ch._region_areas(3.0, resolution), exact, rtol=rtol)


def test_convex_closed_form_is_the_rectangles_and_refuses_what_it_does_not_cover():
    sq = geometry.square(40.0)
    assert np.allclose(polygon_shape.convex_region_areas(sq, 3.0), sq.exact_region_areas(3.0), rtol=1e-12)
    thin = geometry.polygon([(0, 0), (40, 0), (20, 4)])  # a vertex's disc reaches the opposite wall
    assert polygon_shape.convex_region_areas(thin, 3.0) is None
    small = geometry.polygon(geometry.regular_vertices(6, 5.0))
    assert polygon_shape.convex_region_areas(small, 3.0) is None  # discs meet


def test_convex_cover_of_a_one_notch_polygon():
    """The lane kernel's "certainly inside" pieces (Chamber.convex_cover): the L-shape's two arms; every
    piece convex and inside the chamber; none for a circle, a convex polygon or several notches."""
    from replicate import geometry as G

    cover = G.l_shape(40.0).convex_cover
    assert cover.shape[0] == 2
    boxes = []
    for piece in cover:
        rows = piece[piece[:, 2] < 1e300]
        # the box [x0, x1] x [y0, y1] of axis-aligned half-planes n.p <= off
        x1 = min(o for nx, ny, o in rows if nx > 0.5)
        x0 = -min(o for nx, ny, o in rows if nx < -0.5)
        y1 = min(o for nx, ny, o in rows if ny > 0.5)
        y0 = -min(o for nx, ny, o in rows if ny < -0.5)
        boxes.append((round(x0, 9), round(x1, 9), round(y0, 9), round(y1, 9)))
    assert sorted(boxes) == [(0.0, 20.0, 0.0, 40.0), (0.0, 40.0, 0.0, 20.0)]
    rng = np.random.default_rng(0)
    for ch in (G.l_shape(40.0), G.polygon([(0, 0), (40, 0), (20, 8), (40, 40), (0, 40)])):
        cover = ch.convex_cover
        assert len(cover) >= 2
        p = rng.uniform(-1, 41, (20000, 2))
        for piece in cover:
            inside = np.all(p @ piece[:, :2].T - piece[:, 2] <= 0, axis=1)
            assert inside.any() and ch.contains(p[inside], tol=1e-9).all(), "a piece reaches outside the chamber"
        covered = np.zeros(len(p), bool)
        for piece in cover:
            covered |= np.all(p @ piece[:, :2].T - piece[:, 2] <= 0, axis=1)
        assert covered.sum() == ch.contains(p, tol=0.0).sum(), "the pieces together are the chamber"
    assert G.square(40.0).convex_cover.shape[0] == 0 and G.circle(20.0).convex_cover.shape[0] == 0
    two_notches = G.polygon([(0, 0), (40, 0), (40, 40), (30, 40), (30, 20), (20, 20), (20, 40), (0, 40)])
    assert len(two_notches.reflex) == 2 and two_notches.convex_cover.shape[0] == 0


@pytest.mark.parametrize(
    "spec",
    [
        {"shape": "square", "size_mm": 40.0},
        {"shape": "circle", "size_mm": 20.0},
        {"shape": "lshape", "size_mm": 40.0},
        {"shape": "polygon", "vertices": [[0, 0], [30, 0], [0, 4]]},  # a thin wedge: the bound rarely holds
    ]
    + [{"shape": "square", "size_mm": s} for s in (10.61, 11.0, 12.0, 15.0, 20.0)],
)
def test_rod_fits_shortcut_gives_the_monte_carlo_verdict(spec):
    """placement.rod_fits skips the Monte Carlo where an inscribed disc already proves the share above
    the threshold; across rod lengths up to the diameter its verdict is the estimate's own."""
    from replicate import placement

    ch = geometry.from_spec(spec)
    v = ch.vertices if ch.kind != geometry.KIND_CIRCLE else None
    longest = 2 * ch.radius if v is None else np.max(np.hypot(*(v[:, None] - v[None]).transpose(2, 0, 1)))
    for l_r in np.linspace(0.5, 1.05 * longest, 23):
        by_estimate = bool(l_r < longest) and placement.placement_share(spec, l_r) >= placement.MIN_PLACEMENT_SHARE
        assert placement.rod_fits(spec, l_r) == by_estimate, (spec, l_r)


def test_a_shape_registered_in_its_module_is_a_config_shape_without_editing_the_schema(monkeypatch):
    """The schema's allowed chamber shapes are the registry's (shapes.SPECS): a shape module's SPECS entry
    is allowed in ``chambers.*.shape``, a shape no module builds is refused, and the schema file lists none."""
    from replicate import config, shapes

    path = ["properties", "chambers", "additionalProperties", "properties", "shape"]
    raw = config.yaml.safe_load(config.SCHEMA.read_text())
    node = raw
    for k in path:
        node = node[k]
    assert "enum" not in node, "the schema file lists shapes: they belong to the shape modules"
    monkeypatch.setitem(shapes.SPECS, "oval", shapes.SPECS["circle"])
    config._base_schema.cache_clear()
    try:
        doc = config.base_schema()
        assert not [m for m in config.schema_errors({"chambers": {"c": {"shape": "oval", "size_mm": 5.0}}}, doc)
                    if "shape" in m]
        refused = [m for m in config.schema_errors({"chambers": {"c": {"shape": "blob", "size_mm": 5.0}}}, doc)
                   if "chambers.c.shape" in m]
        assert refused and "'oval'" in refused[0] and "'circle'" in refused[0]
    finally:
        config._base_schema.cache_clear()
