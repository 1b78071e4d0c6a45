"""From simulation shards to the observables of one experiment (no fitting here).

For each rod (each lane of each shard, see :func:`replicate.simio.rods`; the
"shard" index of every sample below is this rod index): drop the burn-in, sample the frames every
``analysis.sample_interval_s`` (docs/model.md), then compute the
paper's observables (see :mod:`replicate.observables`) and corner stays (see
:mod:`replicate.events`).  The result is an :class:`Analysis`: the arrays :data:`FIELDS` names, each
sample tagged with its rod so that uncertainties can be estimated across rods, read by name, written
to and read back from its file (results/analysis/{akey}.npz) by :meth:`Analysis.save` and
:meth:`Analysis.load`.
"""
from __future__ import annotations

import json
from types import MappingProxyType
from typing import Mapping

import numpy as np

from . import events, geometry, observables, simio
from .base import differences
from .scenarios import ANALYSIS_KEYS, sim_spec


def sample(data: dict, burn_in_s: float, sample_interval_s: float) -> dict:
    """Frames of one shard after the burn-in, every ``sample_interval_s``."""
    t = data["t"]
    rec = t[1] - t[0] if len(t) > 1 else sample_interval_s
    every = max(1, int(round(sample_interval_s / rec)))
    first = int(np.searchsorted(t, burn_in_s - 1e-9))
    sl = slice(first, None, every)
    # contact_steps: the head rule acted in any step since the previous *sampled* frame.  A frame's
    # contact_steps count the steps ending in (t[j-1], t[j]], so sampled frame s sums frames
    # (s - every, s]; the first sampled frame the interval of that length before it.
    idx = np.arange(first, len(t), every)
    csum = np.concatenate([[0], np.cumsum(data["contact_steps"])])
    cs = csum[idx + 1] - csum[np.maximum(idx - every, -1) + 1]
    return {
        "t": t[sl],
        "centre": data["centre"][sl],
        "theta": data["theta"][sl],
        "length": data["length"][sl],
        "contact_steps": cs,
    }


def heads(chamber: geometry.Chamber, fr: dict) -> tuple:
    """Axis, head position and (polygons) the nearest wall of every sampled frame: what the corner
    regions, the boundary angle and the perimeter coordinate are computed from."""
    axis = observables.axis_of(fr["theta"])
    head = fr["centre"] + 0.5 * fr["length"][:, None] * axis
    near = chamber.wall_nearest(head)  # once for the three (None in a circle)
    return axis, head, near


def analyse_shard(chamber: geometry.Chamber, fr: dict, params: dict) -> dict:
    """Observables of one sampled shard."""
    d_c = params["d_c_mm"]
    d_b = d_c / np.sqrt(2.0)
    axis, head, near = heads(chamber, fr)
    region, corner = chamber.region(head, d_c, near)
    psi_b, wall_dist, normal = observables.boundary_angle(chamber, head, axis, near)
    contact = observables.contact_mask(params["contact_rule"], region, wall_dist, d_b, fr["contact_steps"])
    s = chamber.perimeter_coordinate(head, near)
    # velocities along the wall between consecutive samples, both in contact outside corners (Fig. 3(c,d))
    dt = params["sample_interval_s"]
    vh, vc = observables.parallel_velocities(head, fr["centre"], normal, dt)
    pair = contact[:-1] & contact[1:] & (region[:-1] != geometry.REGION_CORNER) & (region[1:] != geometry.REGION_CORNER)
    stays = events.corner_stays(fr["t"], corner, params["stay_end_rule"], params["min_exit_s"])
    psi_c = observables.corner_angle(chamber, corner, axis)
    member = events.stay_membership(len(fr["t"]), stays)
    in_stay = (member >= 0) & (corner >= 0)
    # the body rule's check on the samples (zero in convex chambers) and the passages of convex corners
    depth = chamber.body_depth(fr["centre"] - 0.5 * fr["length"][:, None] * axis, head)
    entered, followed = observables.notch_passages(chamber, head, contact, d_c)
    return {
        "contact_psi_b": psi_b[contact],
        "contact_s": s[contact],
        "contact_region": region[contact].astype(np.int8),
        "pair_sin_psi_b": np.sin(psi_b[:-1][pair]),
        "pair_v_h": vh[pair],
        "pair_v_c": vc[pair],
        "stay_tau": stays.tau,
        "stay_psi_ci": psi_c[stays.start] if len(stays) else np.zeros(0),
        "stay_corner": stays.corner,
        "stay_t0": fr["t"][stays.start] if len(stays) else np.zeros(0),
        "cens_tau": stays.right_tau,
        "psic_value": psi_c[in_stay],
        "psic_stay": member[in_stay],
        "region_counts": np.bincount(region, minlength=3)[None, :],
        "censored": np.array([stays.censored]),
        "n_frames": np.array([len(fr["t"])]),
        # the rod's analysed span: the resampling blocks of replicate.fits.units cut it
        "rod_t_first": np.array([fr["t"][0] if len(fr["t"]) else np.nan]),
        "rod_t_last": np.array([fr["t"][-1] if len(fr["t"]) else np.nan]),
        "abs_psi_b_contact_mean": np.array([np.abs(psi_b[contact]).mean() if contact.any() else np.nan]),
        "contact_fraction": np.array([contact.mean() if len(contact) else np.nan]),
        "body_cut_fraction": np.array([(depth > 0).mean() if len(depth) else np.nan]),
        "body_depth_max": np.array([depth.max() if len(depth) else np.nan]),
        "notch_entered": np.array([entered]),
        "notch_followed": np.array([followed]),
    }



#: Per-sample arrays (concatenated over shards, with a shard index alongside).
_SAMPLES = {
    "contact": ("contact_psi_b", "contact_s", "contact_region"),
    "pair": ("pair_sin_psi_b", "pair_v_h", "pair_v_c"),
    "stay": ("stay_tau", "stay_psi_ci", "stay_corner", "stay_t0"),
    "cens": ("cens_tau",),  # right-censored stays (lower bounds), cens_shard their rods
    "psic": ("psic_value", "psic_stay"),
}
#: Per-shard arrays (one row per shard).
_PER_SHARD = (
    "region_counts",
    "censored",
    "n_frames",
    "rod_t_first",
    "rod_t_last",
    "abs_psi_b_contact_mean",
    "contact_fraction",
    "body_cut_fraction",
    "body_depth_max",
    "notch_entered",
    "notch_followed",
)


#: The arrays of an :class:`Analysis`: the per-sample ones (each group's with its rod index,
#: ``<group>_shard``), one row per rod, and the chamber's region areas (mm^2) and side (mm)
FIELDS = (
    *(k for group, keys in _SAMPLES.items() for k in (*keys, f"{group}_shard")),
    *_PER_SHARD,
    "region_areas",
    "side_mm",
)
#: What an analysis' file adds (JSON strings): every shard's meta and what it was made from (:func:`made_from`)
FILE_FIELDS = ("shard_meta", "made_from")


class Analysis(Mapping):
    """One run under one analysis: the arrays :data:`FIELDS` names (and, where it comes from or goes to
    its file, :data:`FILE_FIELDS`), read by name (``a["stay_tau"]``), read-only.  Made by
    :func:`analyse_experiment`, written by :meth:`save`, read back by :meth:`load`; a set of arrays that
    lacks one of :data:`FIELDS`, or holds another, is refused (ValueError naming them)."""

    __slots__ = ("_arrays",)

    def __init__(self, arrays: Mapping):
        missing = [k for k in FIELDS if k not in arrays]
        unknown = [k for k in arrays if k not in FIELDS and k not in FILE_FIELDS]
        if missing or unknown:
            raise ValueError(
                "not an analysis: "
                + "; ".join(([f"missing {', '.join(missing)}"] if missing else [])
                            + ([f"unknown {', '.join(unknown)}"] if unknown else []))
                + " (replicate.analysis.FIELDS names its arrays)"
            )
        self._arrays = MappingProxyType(dict(arrays))

    def __getitem__(self, key: str) -> np.ndarray:
        return self._arrays[key]

    def __iter__(self):
        return iter(self._arrays)

    def __len__(self) -> int:
        return len(self._arrays)

    @property
    def n_rods(self) -> int:
        """How many rods (independent units) it holds."""
        return len(self["n_frames"])

    def with_file_fields(self, spec: dict, params: dict, shards: list[dict]) -> Analysis:
        """This analysis with what its file records: the meta of ``shards`` and :func:`made_from`."""
        return Analysis({
            **self._arrays,
            "shard_meta": np.array(json.dumps([simio.shard_meta(d) for d in shards])),
            "made_from": np.array(json.dumps(made_from(spec, params))),
        })

    def save(self, path) -> None:
        """Written to ``path`` (.npz, atomically: :func:`replicate.simio.save_npz`), its arrays in order."""
        simio.save_npz(path, **self._arrays)

    @classmethod
    def load(cls, path, spec: dict, params: dict) -> Analysis:
        """The analysis file ``path``, refused (ValueError naming the file and what differs) unless it
        was made from run ``spec`` under ``params`` and holds an analysis' arrays: the shared cache is
        trusted only where it says what it holds."""
        data = simio.load_npz(path)
        why = mismatch(data, spec, params)
        if not why:
            try:
                return cls(data)
            except ValueError as err:
                why = f"it is {err} (made by other code)"
        raise ValueError(f"analysis file {path} is not run {spec['name']!r} under this analysis: {why}; "
                         "remove it and rerun to rebuild it")


def analyse_experiment(spec: dict, shards: list[dict], params: dict) -> Analysis:
    """Observables of every rod of every shard of an experiment (:class:`Analysis`)."""
    chamber = geometry.from_spec(spec["chamber"])
    # every rod (lane) of every shard is one unit: its own burn-in, stays censored at its ends
    parts = [
        analyse_shard(chamber, sample(r, params["burn_in_s"], params["sample_interval_s"]), params)
        for d in shards
        for r in simio.rods(d)
    ]
    out: dict[str, np.ndarray] = {}
    stay_offset = np.cumsum([0] + [len(p["stay_tau"]) for p in parts])
    for group, keys in _SAMPLES.items():
        for k in keys:
            # psic_stay becomes an index into the concatenated stays
            vals = [p[k] + stay_offset[i] if k == "psic_stay" else p[k] for i, p in enumerate(parts)]
            out[k] = np.concatenate(vals) if vals else np.zeros(0)
        out[f"{group}_shard"] = np.concatenate(
            [np.full(len(p[keys[0]]), i, dtype=np.int16) for i, p in enumerate(parts)]
        )
    for k in _PER_SHARD:
        out[k] = np.concatenate([p[k] for p in parts])
    out["region_areas"] = chamber.region_areas(params["d_c_mm"])
    out["side_mm"] = np.array(chamber.side_mm)
    return Analysis(out)


def made_from(spec: dict, params: dict) -> dict:
    """What an analysis file was made from: its run (what its shards depend on) and the analysis
    settings its observables depend on (:data:`ANALYSIS_KEYS`): the cache key's ingredients, kept in
    the file so that a file copied or left over under another key is caught (:func:`mismatch`)."""
    return json.loads(json.dumps({"spec": sim_spec(spec), "analysis": {k: params[k] for k in ANALYSIS_KEYS}}))


def mismatch(data: Mapping, spec: dict, params: dict) -> str | None:
    """Why the loaded analysis file ``data`` is not run ``spec`` under analysis ``params``, or None."""
    if "made_from" not in data:
        return "it records no run and analysis settings (made by older code): remove it and rerun"
    got, want = json.loads(str(data["made_from"])), made_from(spec, params)
    diff = differences(want, got)
    if diff:
        return f"it was made from other settings (differing: {', '.join(diff[:6])}{' ...' if len(diff) > 6 else ''})"
    return None


def analyse_files(spec: dict, shard_paths: list, params: dict, out_path, loaded: dict | None = None) -> str:
    """Load an experiment's shard files, analyse them (:func:`analyse_experiment`) and write
    ``out_path`` (results/analysis/{akey}.npz, with every shard's meta: :meth:`Analysis.save`);
    returns the log line.  What rules analyse_experiment (one experiment) and analyse_batch_*
    (several) run; ``loaded`` (path -> shard), if given, keeps the shards read for the next analysis
    of the same run."""
    loaded = {} if loaded is None else loaded
    for p in shard_paths:
        if p not in loaded:
            loaded[p] = simio.load_npz(p)
    shards = [loaded[p] for p in shard_paths]
    for k, (p, d) in enumerate(zip(shard_paths, shards)):  # a shard of other physics is never analysed as this run's
        why = simio.spec_mismatch(simio.shard_meta(d), spec, k)
        if why:
            raise ValueError(
                f"shard {p} is not shard {k} of run {spec['name']!r}: {why}; remove it and rerun to rebuild it"
            )
    out = analyse_experiment(spec, shards, params)
    out.with_file_fields(spec, params, shards).save(out_path)
    frames, stays = int(out["n_frames"].sum()), len(out["stay_tau"])
    return f"{spec['name']}: {len(shards)} shards, {frames} sampled frames, {stays} corner stays"
