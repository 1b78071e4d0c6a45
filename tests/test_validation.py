"""Every invalid input gets a ValueError naming the parameter, its value and what is allowed."""
import numpy as np
import pytest

from replicate import dynamics, geometry

SQ = geometry.square(40.0)
RNG = np.random.default_rng


def run(model=None, chamber=SQ, **kw):
    args = dict(duration=1.0, rng=RNG(0))
    args.update(kw)
    return dynamics.simulate(chamber, model or dynamics.RodModel(dt=0.01), **args)


@pytest.mark.parametrize(
    "field,value,match",
    [
        ("D_r", -0.1, r"D_r: got -0\.1, allowed: a finite diffusion coefficient >= 0"),
        ("D_t", -1.0, r"D_t: got -1\.0, allowed"),
        ("D_l", -3.6, r"D_l: got -3\.6, allowed"),
        ("dt", 0.0, r"dt: got 0\.0, allowed: a finite time step > 0"),
        ("dt", -0.01, r"dt: got -0\.01"),
        ("v_r", float("nan"), r"v_r: got nan"),
        ("l_r", 0.0, r"l_r: got 0\.0"),
        ("sliding", "bounce", r"sliding: got 'bounce', allowed: one of"),
        ("max_retries", -1, r"max_retries: got -1"),
        ("l_min", 20.0, r"l_min: got 20\.0, allowed: a length in \(0, l_r=15\.0\]"),
        ("l_max", 10.0, r"l_max: got 10\.0, allowed: a length >= l_r"),
    ],
)
def test_bad_model_parameter(field, value, match):
    with pytest.raises(ValueError, match=match):
        run(dynamics.RodModel().with_(**{field: value}))


def test_record_interval_not_multiple_of_dt():
    with pytest.raises(ValueError, match=r"record_interval: got 0\.015 s, allowed: a whole multiple"):
        run(record_interval=0.015)


def test_record_interval_nonpositive():
    with pytest.raises(ValueError, match=r"record_interval: got 0"):
        run(record_interval=0)


def test_duration_not_multiple_of_dt():
    with pytest.raises(ValueError, match=r"duration: got 1\.005 s, allowed: a whole multiple"):
        run(duration=1.005)


def test_rod_cannot_be_placed():
    with pytest.raises(
        ValueError, match=r"l_r: got 15\.0 mm, a rod of this length cannot be placed in chamber 'square10'"
    ):
        run(chamber=geometry.square(10.0))


def test_initial_state_outside():
    with pytest.raises(ValueError, match=r"initial: got .* allowed: a rod with head and tail inside"):
        run(initial=[1.0, 1.0, 0.0, 15.0])


def test_polygon_not_simple():
    with pytest.raises(ValueError, match=r"edges 0 and 2 intersect; the polygon is not simple"):
        geometry.polygon([(0, 0), (10, 10), (10, 0), (0, 10)])


def test_polygon_clockwise():
    with pytest.raises(ValueError, match=r"vertices must be counter-clockwise"):
        geometry.polygon([(0, 0), (0, 10), (10, 10), (10, 0)])


def test_rng_must_be_generator():
    with pytest.raises(ValueError, match=r"rng: got RandomState, allowed: a numpy.random.Generator"):
        run(rng=np.random.RandomState(0))


def test_bad_peclet():
    with pytest.raises(ValueError, match=r"Pe: got -1"):
        dynamics.RodModel.from_peclet(-1)


def test_unknown_chamber_shape():
    with pytest.raises(ValueError, match=r"chamber shape: got 'hexagon', allowed"):
        geometry.from_spec({"shape": "hexagon", "size_mm": 10})
