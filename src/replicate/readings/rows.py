"""The readings search's rows, typed: a screened reading (:class:`Screened`, one per screening, cell and
distinct analysis: :func:`replicate.readings.screen`) and a refined evaluation (:class:`Refined`, one per
calibrated reading, D_l variant and fit methods: :func:`replicate.readings.refine`).

A row is a dict only at the JSON edge (:meth:`as_dict`, :meth:`from_dict`, :func:`load_rows`,
:func:`dump_rows`): the screens' files keep their bytes (the record's digests: the fields in this order), and
a file whose rows lack a field or hold one no field names is refused by name.  The nested parts (the cell,
the analysis, the score, the numbers per Pe) stay the JSON mappings they are.
"""
from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass


class _Row:
    """What both row types share: the JSON edge."""

    #: fields written only where they hold a value (a row without them has the old file's bytes)
    OPTIONAL: tuple = ()

    def as_dict(self) -> dict:
        out = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name in self.OPTIONAL and v is None:
                continue
            out[f.name] = v
        return out

    @classmethod
    def from_dict(cls, d: dict, where: str = "a row"):
        names = [f.name for f in dataclasses.fields(cls)]
        unknown = [k for k in d if k not in names]
        missing = [f.name for f in dataclasses.fields(cls)
                   if f.name not in d and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
        if unknown or missing:
            raise ValueError(f"{where}: {cls.__name__} fields {missing} missing, entries {unknown} are no field of "
                             f"{cls.__module__}.{cls.__name__}")
        return cls(**d)

    def replace(self, **changes):
        return dataclasses.replace(self, **changes)


@dataclass(frozen=True, kw_only=True)
class Screened(_Row):
    """One screened reading: a cell's distinct analysis in one screening, with its calibration numbers
    (:func:`replicate.readings.screening.screen_row`)."""

    OPTIONAL = ("rel_se_main_first",)

    #: the screening's index (its own random streams)
    screening: int
    #: the simulation choices (a cell of the search: replicate.readings.cells)
    cell: dict
    cell_name: str
    #: the frame interval of the cell's runs (s)
    record_interval_s: float
    #: the analysis fields (replicate.readings.SPACE.fields)
    analysis: dict
    #: the grid values this one computation stands for
    stands_for: list
    #: z and verdict of every calibration claim, their sums (replicate.readings.score)
    score: dict
    #: the calibration sum of z^2
    calibration: float
    #: <tau> at every Pe of the sweep ("13" -> value, se, ci, n)
    tau_of_pe: dict
    #: the Pe at which <tau> reaches the experiment's level
    pe37: dict | None
    #: se(<tau>)/<tau> at Pe_main, and the stays there (all, and >= tau_split_s)
    rel_se_main: float
    n_stays_main: int
    n_long_main: int
    #: stays >= tau_split_s per rod-second at Pe_main, and the rod-seconds analysed there
    long_rate_main: float
    rod_s_main: float
    #: the runs it was evaluated on
    runs: list
    #: rods the screening's top-up added at Pe_main (0: none)
    topup_lanes: int = 0
    #: rel_se_main before the top-up (written only for a reading topped up)
    rel_se_main_first: float | None = None


@dataclass(frozen=True, kw_only=True)
class Refined(_Row):
    """One refined evaluation: a calibrated reading on its cell's refined runs, under one D_l variant and
    one pair of fit methods (:func:`replicate.readings.refinement.refine`)."""

    cell: dict
    cell_name: str
    analysis: dict
    record_interval_s: float
    stands_for: list
    #: screening index (as text) -> its calibration numbers, for every screening it calibrated in
    screenings: dict
    #: the D_l variant (replicate.readings.dl_name) and the fit methods
    dl: str
    tau_fit: str
    psi_fit: str
    #: rods per run, and the refinement's round (2: with the second round's rods)
    lanes: int
    round: int
    #: z and verdict of every held-out claim, their sum
    score: dict
    validation: float
    #: stays >= tau_split_s and se(tau_b)/tau_b, at D_l = 0 and with D_l ("Dl0", "Dl3.6")
    n_long: dict
    rel_se_tau_b: dict
    #: whether tau_b rests on the statistics asked for (refine.min_long_stays or max_rel_se_tau_b)
    statistics_met: bool
    #: Fig. 9's fitted numbers (value, se, ci, n)
    numbers: dict

    @property
    def calibration_score(self) -> float:
        """Its reading's calibration score: screening 1's where it calibrated there, else the lowest."""
        s = self.screenings
        return s["0"]["calibration"] if "0" in s else min(x["calibration"] for x in s.values())


def load_rows(paths, kind: type) -> list:
    """The rows of every file of ``paths`` (JSON lists) as ``kind`` (Screened or Refined), a file's row
    refused by name where it does not match the type."""
    out = []
    for p in paths:
        with open(p) as fh:
            out += [kind.from_dict(d, where=f"{p}, row {i}") for i, d in enumerate(json.load(fh))]
    return out


def dump_rows(rows) -> list[dict]:
    """The rows as the JSON files hold them."""
    return [r.as_dict() for r in rows]
