"""The plot data between a figure's measurement and its drawing, typed at the drawing (issue 50, item 2).

A measurement (``replicate.figures.<target>.measure``) returns its plot data as a mapping: a name -> an array or
a number, or a name -> {tag -> array or number} where the figure draws one curve per run, per D_l or per movie
(``{"Ppsic": {"Dl0": ..., "Dl3.6": ...}}``).  The measure job writes it flat (:func:`flatten`: a tagged entry as
``<name>@<tag>``, in its order) to ``{root}/plotdata/<target>.npz``.  The drawing module declares what it reads
as a frozen dataclass ``Plot``, a subclass of :class:`PlotData`; ``Plot.from_arrays`` builds it from the file and
refuses one that lacks a field or holds an entry no field names, by name, so a measurement and its drawing that
disagree fail at the plot job with the keys, not as a KeyError.  The drawing reads attributes (``data.split``,
``data.Ppsic["Dl0"]``), never a key it rebuilds from strings.

A field's annotation says how it is read back: ``np.ndarray`` as stored; ``float``, ``int`` or ``str`` from a
0-d array; ``Tagged`` (tag -> array) or ``TaggedFloat`` (tag -> float) from its ``<name>@<tag>`` entries, in the
file's order; a field with a default is optional (a file without it, or a tagged field without entries, gets
the default).  The drawing modules import only this module and numpy from here, so the plot job's inputs stay
the drawing's own code (``replicate.workflow_plan``: ``plot_src``)."""
from __future__ import annotations

import dataclasses
import types
import typing
from collections.abc import Mapping

import numpy as np

#: a tagged field: tag -> array (one curve per run, per D_l, per movie ...)
Tagged = dict[str, np.ndarray]
#: a tagged field of numbers: tag -> float
TaggedFloat = dict[str, float]
#: what separates a tagged field's name from its tag in the file
SEP = "@"
_SCALARS = {float: float, int: int, str: str}


def flatten(plot: Mapping) -> dict[str, np.ndarray]:
    """A measurement's plot data as the arrays of its file: ``{name: {tag: v}}`` becomes ``name@tag``."""
    out = {}
    for name, v in plot.items():
        if SEP in name:
            raise ValueError(f"plot data entry {name!r}: a name may not hold {SEP!r} (it separates a tag)")
        if isinstance(v, Mapping):
            for tag, x in v.items():
                out[f"{name}{SEP}{tag}"] = np.asarray(x)
        else:
            out[name] = np.asarray(v)
    return out


def _kind(hint):
    """How a field is read back: 'array', a scalar type, or ('tagged', value type)."""
    args = [a for a in typing.get_args(hint) if a is not type(None)]
    if typing.get_origin(hint) in (typing.Union, types.UnionType) and len(args) == 1:  # X | None
        hint = args[0]
    if hint is np.ndarray:
        return "array"
    if hint in _SCALARS:
        return _SCALARS[hint]
    if typing.get_origin(hint) is dict:
        value = typing.get_args(hint)[1]
        return ("tagged", _SCALARS.get(value, np.asarray))
    raise TypeError(f"plot data field type {hint!r}: allowed np.ndarray, float, int, str, Tagged, TaggedFloat")


@dataclasses.dataclass(frozen=True)
class PlotData:
    """Base of the drawings' ``Plot`` types (see the module's text)."""

    @classmethod
    def from_arrays(cls, arrays: Mapping[str, np.ndarray], source: str = "plot data"):
        """The ``Plot`` of a file's arrays (``simio.load_npz``); a missing field or an unknown entry is refused."""
        hints = typing.get_type_hints(cls)
        tagged: dict[str, dict] = {}
        plain: dict[str, np.ndarray] = {}
        for key, arr in arrays.items():
            name, _, tag = key.partition(SEP)
            (tagged.setdefault(name, {}).__setitem__(tag, arr) if tag else plain.__setitem__(name, arr))
        values, known = {}, set()
        for f in dataclasses.fields(cls):
            known.add(f.name)
            kind = _kind(hints[f.name])
            if isinstance(kind, tuple):
                if f.name in tagged:
                    values[f.name] = {t: kind[1](a) for t, a in tagged[f.name].items()}
            elif f.name in plain:
                values[f.name] = plain[f.name] if kind == "array" else kind(plain[f.name])
            has_default = f.default is not dataclasses.MISSING or f.default_factory is not dataclasses.MISSING
            if f.name not in values and not has_default:
                raise ValueError(f"{source}: no {f.name!r} ({cls.__module__}.{cls.__qualname__} needs it; "
                                 f"the file holds {sorted(arrays)})")
        unknown = sorted(k for k in arrays if k.partition(SEP)[0] not in known)
        if unknown:
            raise ValueError(f"{source}: entries {unknown} are no field of {cls.__module__}.{cls.__qualname__} "
                             f"(its fields: {sorted(known)}); the measurement and the drawing disagree")
        return cls(**values)
