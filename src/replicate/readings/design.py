"""The readings search's design: the space (cells of the simulation choices, D_l variants, the
analysis grid, the same computation once), the runs' specs and names, and the score (the
scorecard's z per claim, summed).  Fixed by ``choices:`` and ``readings:`` in config.yaml.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

from .. import choices, events, paper, runspec, scorecard
from .rows import Refined

#: the sampling value meaning "every frame of the run" (declared with the choices)
FRAMES = choices.FRAMES
#: the simulation dimensions of a cell, in the order their ``applies`` conditions are read (the
#: search's simulation dimensions but the D_l run's own: replicate.choices)
CELL_DIMS = tuple(d for d in choices.READINGS_DIMENSIONS["simulation"] if d not in choices.DL_RUN_DIMENSIONS)
#: the cell dimensions :func:`cell_name` names in its own way (every other one as -<dimension><value>)
NAMED_CELL_DIMS = ("dt_s", "sliding", "wall_rule", "corner_normal", "head_rule_realisation")
#: a cell dimension added later: rows of a search made before it hold its default (reading_key)
LATER_DIMS = {"head_rule_realisation": "exact"}
#: the D_l run's own dimensions
DL_DIMS = choices.DL_RUN_DIMENSIONS
#: fit methods (held-out claims only): choice -> the fig9 metric name part of each method
FITS = choices.FIT_DIMENSIONS


def get_key(cfg: dict, key: str):
    node = cfg
    for part in key.split("."):
        node = node[part]
    return node


def cells(cfg: dict) -> list[dict]:
    """Every combination of the cell dimensions' grids (``readings.simulation``), a choice with
    ``applies`` (key -> a value, or a list of values) and ``applies_min`` (key -> the smallest value)
    only where its conditions hold (else at its default)."""
    sim, ch = cfg["readings"]["simulation"], cfg["choices"]
    key_dim = {ch[d]["key"]: d for d in CELL_DIMS}
    out = [{}]

    def holds(cell, d):
        at = lambda k: cell.get(key_dim.get(k), get_key(cfg, k))  # noqa: E731
        eq = all(at(k) in (v if isinstance(v, list) else [v]) for k, v in (ch[d].get("applies") or {}).items())
        return eq and all(at(k) >= v for k, v in (ch[d].get("applies_min") or {}).items())

    for d in CELL_DIMS:
        grown = []
        for cell in out:
            ok = holds(cell, d)
            for v in (sim[d] if ok else [get_key(cfg, ch[d]["key"])]):
                grown.append({**cell, d: v})
        out = grown
    return out


def dl_variants(cfg: dict) -> list[dict]:
    sim = cfg["readings"]["simulation"]
    return [{"length_bounds": [float(b[0]), float(b[1])], "dt_follows_length": bool(f)}
            for b, f in itertools.product(sim["length_bounds_mm"], sim["dt_follows_length"])]


def cell_name(cfg: dict, cell: dict) -> str:
    """A short name (part of the run names, so of their random streams): dt, sliding, wall rule, the
    corner normal and the head rule's realisation where they are not the default, then every later
    cell dimension where it is not the model's value, as ``-<dimension><value>`` (so that a new searched
    choice needs no name of its own here, and the names of the cells made before it do not change)."""
    name = f"dt{cell['dt_s']:g}-{cell['sliding']}-{cell['wall_rule']}"
    if cell["corner_normal"] != cfg["model"]["corner_normal"]:
        name += f"-{cell['corner_normal']}"
    if cell.get("head_rule_realisation", "exact") != cfg["model"]["head_rule_realisation"]:
        name += "-single"
    for d in CELL_DIMS:
        if d not in NAMED_CELL_DIMS and d in cell and cell[d] != cfg["model"].get(d):
            name += f"-{d}{cell[d]}"
    return name


def dl_name(v: dict) -> str:
    lo, hi = v["length_bounds"]
    return f"l{lo:g}-{hi:g}" + ("-dtl" if v["dt_follows_length"] else "")


def model_of(cfg: dict, cell: dict, dl: dict | None = None) -> dict:
    """The model section of a cell (and D_l variant): the config's, with the reading's choices."""
    m = dict(cfg["model"], **{d: cell.get(d, LATER_DIMS.get(d)) for d in CELL_DIMS})
    if dl is not None:
        lo, hi = dl["length_bounds"]
        m["length"] = dict(m["length"], l_min_mm=float(lo), l_max_mm=float(hi))
        m["dt_follows_length"] = dl["dt_follows_length"]
    return m


def record_interval(dt: float, frames_s: float) -> float:
    """Frames of a reading's runs: every step for a step of at least ``frames_s``, else the smallest
    multiple of dt at or above it."""
    return dt if dt >= frames_s else dt * math.ceil(frames_s / dt - 1e-9)


def whole_frames(duration: float, rec: float) -> float:
    """``duration`` rounded up to a whole number of frames (a step of 0.862 s does not tile 10000 s)."""
    return rec * math.ceil(duration / rec - 1e-9)


def merged_exit_lengths(min_exit_s: float, si: float) -> int:
    """How many exit lengths (k = 1, 2, ... sampling intervals) a minimum exit merges: k si < m
    (to events.EXIT_TOL_S); 0 is any exit."""
    return max(0, math.ceil((min_exit_s - events.EXIT_TOL_S) / si - 1e-9) - 1) if min_exit_s > events.EXIT_TOL_S else 0


def _number(v):
    """A grid value as a reading holds it: a number as a float, anything else (FRAMES, a rule) as given."""
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v


#: how a derived analysis field is made (choices.AnalysisField.derive): (its grid value, or None where it
#: has no grid; the fields before it; the run's frame interval rec) -> its value
DERIVATIONS = {
    # a sampling interval rounded up to whole frames of the run; FRAMES: every frame
    "whole_frames": lambda v, a, rec: rec if v == FRAMES else rec * math.ceil(float(v) / rec - 1e-9),
    # the stay end rule a minimum exit sets (the min_exit_s choice's ``also``)
    "min_exit_rule": lambda v, a, rec: "min_exit",
    # the exit lengths a minimum exit merges at the reading's sampling interval (0: any exit)
    "merged_exit_lengths": lambda v, a, rec: merged_exit_lengths(a["min_exit_s"], a["sample_interval_s"]),
}


@dataclass(frozen=True)
class SearchSpace:
    """The readings search's space, declared once: its simulation dimensions (a cell's, the D_l run's),
    its fit methods and a reading's analysis fields (``replicate.choices``: SEARCHED_ANALYSIS), the grids
    from ``choices:`` in config.yaml (``readings.simulation`` / ``readings.analysis``).  The analysis grid
    (:meth:`grid`), the reading key (:meth:`key`), the tables' columns (:attr:`columns`), the protocol
    writer (:meth:`protocol`) and the summary's per-value statements (:meth:`values`) iterate over it."""

    cell_dims: tuple
    dl_dims: tuple
    fits: tuple
    analysis: tuple

    def _ranked(self, place: str) -> tuple:
        return tuple(f.name for f in sorted((f for f in self.analysis if getattr(f, place) is not None),
                                             key=lambda f: getattr(f, place)))

    @property
    def fields(self) -> tuple:
        """A screened row's analysis fields, in its order."""
        return tuple(f.name for f in self.analysis)

    @property
    def key_fields(self) -> tuple:
        """The analysis fields that identify a reading (with its cell), in the key's order."""
        return self._ranked("key")

    @property
    def columns(self) -> tuple:
        """The analysis fields the tables (table.csv, refined.csv) show, in their order."""
        return self._ranked("column")

    @property
    def gridded(self) -> tuple:
        """The analysis fields a grid gives, in the row's order (the product's order)."""
        return tuple(f for f in self.analysis if f.grid)

    def key(self, cell: dict, analysis: dict, without: tuple = ()) -> tuple:
        """What identifies a screened reading across screenings: its cell (``without``: cell dimensions
        left out, a twin under another value) and its analysis' key fields (a float rounded to 1e-9)."""
        return tuple(cell.get(d, LATER_DIMS.get(d)) for d in self.cell_dims if d not in without) + tuple(
            round(analysis[k], 9) if isinstance(analysis[k], float) else analysis[k] for k in self.key_fields)

    def grid(self, cfg: dict, rec: float) -> list[dict]:
        """The distinct analyses of a run recorded every ``rec`` s: every combination of the analysis grids,
        those that are the same computation (the same key) once, with the grid values each ``stands_for``
        (those of the fields that may merge: :attr:`choices.AnalysisField.listed`)."""
        an = cfg["readings"]["analysis"]
        rows: dict = {}
        for values in itertools.product(*(an[f.grid] for f in self.gridded)):
            given = {f.name: v for f, v in zip(self.gridded, values)}
            a: dict = {}
            for f in self.analysis:
                a[f.name] = DERIVATIONS[f.derive](given.get(f.name), a, rec) if f.derive else _number(given[f.name])
            row = rows.setdefault(self.key({}, a), dict(a, stands_for=[]))
            row["stands_for"].append({f.grid: _number(given[f.name]) for f in self.gridded if f.listed})
        return list(rows.values())

    def combinations(self, cfg: dict) -> int:
        """How many combinations of the screening's discrete choices there are (before merging): cells x
        the analysis grids."""
        an = cfg["readings"]["analysis"]
        return len(cells(cfg)) * math.prod(len(an[f.grid]) for f in self.gridded)

    def protocol(self, analysis: dict) -> dict:
        """A reading's analysis as a protocol's ``analysis:`` section sets it."""
        return {f.name: analysis[f.name] for f in self.analysis if f.protocol}

    def values(self, cfg: dict) -> list[tuple[str, object, callable]]:
        """(dimension label, grid value, test on a row (its ``analysis``) and one of its stands_for entries) for every
        value of every analysis grid: a listed field's grid value is read from stands_for, another's from
        the row's analysis."""
        an = cfg["readings"]["analysis"]
        out = []
        for f in self.gridded:
            for v in an[f.grid]:
                if f.listed:
                    out.append((f.label, v, lambda r, s, g=f.grid, v=_number(v): s[g] == v))
                else:
                    out.append((f.label, v, lambda r, s, n=f.name, v=_number(v): r.analysis[n] == v))
        return out

    def probes(self, cfg: dict):
        """Every combination of the analysis grids before merging, as (analysis, stands_for entry) of
        the fields :meth:`values` tests (a derived field is not made)."""
        an = cfg["readings"]["analysis"]
        for values in itertools.product(*(an[f.grid] for f in self.gridded)):
            yield ({f.name: _number(v) for f, v in zip(self.gridded, values) if not f.listed},
                   {f.grid: _number(v) for f, v in zip(self.gridded, values) if f.listed})


#: the search's space (its grids are config.yaml's, read where a method is given the config)
SPACE = SearchSpace(CELL_DIMS, DL_DIMS, FITS, choices.SEARCHED_ANALYSIS)


def analysis_grid(cfg: dict, rec: float) -> list[dict]:
    """The distinct analyses of a run recorded every ``rec`` s (:meth:`SearchSpace.grid`)."""
    return SPACE.grid(cfg, rec)


def combinations(cfg: dict) -> int:
    return SPACE.combinations(cfg)


def run_spec(
    cfg: dict,
    *,
    name: str,
    chamber: dict,
    Pe: float,
    model: dict,
    length_fluctuations: bool,
    lanes: int,
    duration_s: float,
    record_interval_s: float,
    v_r: float | None = None,
    n_shards: int = 1,
) -> dict:
    """A readings run's spec (replicate.runspec.make): one shard unless ``n_shards`` says more, its
    duration rounded up to whole frames (:func:`whole_frames`)."""
    return runspec.make(
        cfg,
        name=name,
        chamber=chamber,
        Pe=Pe,
        model=model,
        v_r=v_r,
        length_fluctuations=length_fluctuations,
        n_shards=n_shards,
        lanes=lanes,
        duration_s=whole_frames(duration_s, record_interval_s),
        record_interval_s=record_interval_s,
    ).as_dict()


def square_and_circle(cfg: dict) -> tuple[dict, dict]:
    return (
        cfg["chambers"].get("square40", {"shape": "square", "size_mm": 40.0}),
        cfg["chambers"].get("circle20", {"shape": "circle", "size_mm": 20.0}),
    )


#: run names of the screening start with this and the screening's index (workflow: simulated in batches)
SCREEN_PREFIX = "rd"
#: run names of the refinement
REFINE_PREFIX = "rf"


def claims(rc: dict) -> tuple[list[dict], list[dict]]:
    """The calibration and the held-out (validation) claims, from workflow/paper_values.yaml."""
    by_id = {c["id"]: c for c in paper.load()["claims"]}
    return [by_id[i] for i in rc["calibration"]], [by_id[i] for i in rc["validation"]]


def discrepancy(claim: dict, z: float) -> float:
    """A claim's term of the score: z^2 for a value ("equals the paper within its tolerance"); for an
    ordering claim ("below"/"above" a reference) only the wrong side counts, max(0, z)^2 or
    max(0, -z)^2, so a claim met by a wide margin adds nothing."""
    if claim["compare"] == "below":
        return max(0.0, z) ** 2
    if claim["compare"] == "above":
        return max(0.0, -z) ** 2
    return z * z


def score(metrics: dict, calib: list[dict], valid: list[dict]) -> dict:
    """z and verdict of every claim, and the two sums of z^2 (a claim without a z, e.g. not measured,
    counts as missing and is listed; a reading missing a calibration claim scores inf)."""
    terms, missing, verdicts = {}, [], {}
    for c in calib + valid:
        ev = scorecard.evaluate(c, metrics)
        verdicts[c["id"]] = ev["verdict"]
        z = ev["z"]
        if z is None or not math.isfinite(z):
            missing.append(c["id"])
        else:
            terms[c["id"]] = z
    s_cal = sum(discrepancy(c, terms[c["id"]]) for c in calib if c["id"] in terms)
    s_val = sum(discrepancy(c, terms[c["id"]]) for c in valid if c["id"] in terms)
    return {"z": terms, "missing": missing, "calibration": s_cal if all(c["id"] in terms for c in calib) else math.inf,
            "validation": s_val, "validation_n": sum(c["id"] in terms for c in valid), "verdicts": verdicts}


def metric_numbers(m: dict | None) -> dict | None:
    return None if m is None else {k: m.get(k) for k in ("value", "se", "ci_low", "ci_high", "n")}


def reading_key(row, without: tuple = ()) -> tuple:
    """What identifies a screened reading (a Screened or Refined row) across screenings
    (:meth:`SearchSpace.key`)."""
    return SPACE.key(row.cell, row.analysis, without)


def as_protocol(cfg: dict, row) -> dict:
    """A reading (a Screened or Refined row) as a scenario overlay (model and analysis sections) for
    ``protocols/``: a refined one with its D_l variant and fit methods."""
    model = {d: row.cell.get(d, LATER_DIMS.get(d)) for d in CELL_DIMS}
    an = SPACE.protocol(row.analysis)
    if isinstance(row, Refined):
        v = next(v for v in dl_variants(cfg) if dl_name(v) == row.dl)
        model["length"] = {"l_min_mm": v["length_bounds"][0], "l_max_mm": v["length_bounds"][1]}
        model["dt_follows_length"] = v["dt_follows_length"]
        an.update(tau_fit=row.tau_fit, psi_fit=row.psi_fit)
    return {"model": model, "analysis": an}
