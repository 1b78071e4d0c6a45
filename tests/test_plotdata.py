"""The plot data between a measurement and its drawing (replicate.plotdata; issue 50, item 2): every drawing
declares a typed ``Plot``, a file goes through it and back unchanged, and a file the drawing does not expect is
refused by name."""
from __future__ import annotations

import typing
from dataclasses import dataclass, field, fields
from importlib import import_module

import numpy as np
import pytest

from replicate import figures, simio
from replicate.plotdata import PlotData, Tagged, TaggedFloat, _kind, flatten


@dataclass(frozen=True)
class _Plot(PlotData):
    curve: np.ndarray
    side: float
    name: str
    n: int
    by_run: Tagged
    fit: TaggedFloat
    extra: Tagged = field(default_factory=dict)
    title: float | None = None


def _measured():
    return {"curve": np.arange(3.0), "side": 40.0, "name": "square", "n": 7,
            "by_run": {"Dl0": np.ones(2), "Dl3.6": np.zeros(2)}, "fit": {"vh": 1.5, "vc": np.nan}}


def test_a_measurement_goes_through_its_file_and_back(tmp_path):
    path = tmp_path / "p.npz"
    simio.save_npz(path, **flatten(_measured()))
    d = _Plot.from_arrays(simio.load_npz(path))
    assert d.side == 40.0 and isinstance(d.side, float) and d.name == "square" and d.n == 7
    np.testing.assert_array_equal(d.curve, np.arange(3.0))
    assert list(d.by_run) == ["Dl0", "Dl3.6"]  # the tags in the measurement's order
    np.testing.assert_array_equal(d.by_run["Dl3.6"], np.zeros(2))
    assert d.fit["vh"] == 1.5 and np.isnan(d.fit["vc"]) and isinstance(d.fit["vh"], float)
    assert d.extra == {} and d.title is None  # the optional fields take their defaults


def test_a_missing_field_and_an_unknown_entry_are_refused_by_name():
    arrays = flatten(_measured())
    with pytest.raises(ValueError, match=r"no 'side'"):
        _Plot.from_arrays({k: v for k, v in arrays.items() if k != "side"}, source="x.npz")
    with pytest.raises(ValueError, match=r"no 'by_run'"):  # a tagged field without one entry is missing
        _Plot.from_arrays({k: v for k, v in arrays.items() if not k.startswith("by_run@")})
    with pytest.raises(ValueError, match=r"entries \['psi_c_mean_fit_Dl0'\] are no field"):
        _Plot.from_arrays(dict(arrays, psi_c_mean_fit_Dl0=np.array(0.5)))
    with pytest.raises(ValueError, match=r"may not hold '@'"):
        flatten({"a@b": 1.0})


def test_every_drawing_declares_its_plot_data():
    """Every figure target's drawing reads a typed Plot (the movies' render job too), each field of a kind the
    file can hold."""
    for name in figures.REGISTRY:
        mod = import_module(f"replicate.drawings.{name}")
        assert issubclass(mod.Plot, PlotData), name
        hints = typing.get_type_hints(mod.Plot)
        assert [_kind(hints[f.name]) for f in fields(mod.Plot)], name
