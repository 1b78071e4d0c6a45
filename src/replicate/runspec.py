"""A run's spec: what one simulation run is (its chamber, model, Pe, rods, durations, frames, seed).

Every run the workflow simulates is built by :func:`make`, keyword by keyword: the plan's runs
(``replicate.plan``: the named experiments, the figures' generated runs through ``add``, the
sensitivity study's) and the readings search's (``replicate.readings.design``).  :class:`RunSpec`
names its fields, and a shard is simulated from one (``replicate.shards.run_shard``); the plan, the
Snakemake rules and the shard and spec files carry it as the dict :meth:`RunSpec.as_dict` gives
(``spec.json``, a shard's meta, a job's params, the cache keys of ``replicate.scenarios``), the same
keys in the same order as ever, so no run, seed or key changes: the dict is the JSON edge, read back
by :meth:`RunSpec.from_dict`.
"""
from __future__ import annotations

from dataclasses import dataclass, fields

#: how the rods start where a spec names no ``start`` (``replicate.dynamics.STARTS``)
DEFAULT_START = "uniform"
#: the fields of a run its shards do not depend on (analysis settings a spec carries): not part of
#: what a shard cache key stands for (``replicate.scenarios.sim_key``), nor of ``spec.json``
NOT_SIMULATED = ("burn_in_s",)


def model_params(m: dict, Pe: float, v_r: float | None, fluct: bool) -> dict:
    """RodModel keyword arguments from the ``model`` config section.

    Without length fluctuations the length bounds and ``dt_follows_length`` cannot
    matter, so they are set to their neutral values: runs that differ only there
    are the same physics and run once.
    """
    v = m["v_r_mm_s"] if v_r is None else v_r
    l_r = m["l_r_mm"]
    return {
        "v_r": float(v),
        "l_r": float(l_r),
        "D_r": float(v / (Pe * l_r)),  # Pe = v_r / (D_r l_r), Sec. IV B
        "D_t": m["D_t_mm2_s"],
        "D_l": float(m["length"]["D_l_mm2_s"]) if fluct else 0.0,
        "l_min": float(m["length"]["l_min_mm"]) if fluct else None,
        "l_max": float(m["length"]["l_max_mm"]) if fluct else None,
        "dt": float(m["dt_s"]),
        "sliding": m["sliding"],
        "wall_rule": m["wall_rule"],
        "corner_normal": m["corner_normal"],
        "body_rule": m["body_rule"],
        "dt_follows_length": bool(m["dt_follows_length"]) if fluct else False,
        "max_retries": int(m["max_retries"]),
        # only where it is not the default, so that the runs made before the choice existed keep their keys
        **({"head_rule_realisation": m["head_rule_realisation"]}
           if m.get("head_rule_realisation", "exact") != "exact" else {}),
    }


@dataclass(frozen=True, kw_only=True)
class RunSpec:
    """One simulation run.  Built by :func:`make`; read from a spec dict by :meth:`from_dict`; carried
    as the dict :meth:`as_dict` gives (the field order is the dict's key order)."""

    name: str
    """The run's name (a file name's stem; part of its random streams, ``replicate.seeds``)."""
    chamber: dict
    """The chamber spec (``shape``, ``size_mm`` in mm or ``vertices`` in mm: ``replicate.geometry.from_spec``)."""
    Pe: float
    """Pe, the Peclet number v_r / (D_r l_r) (dimensionless, Sec. IV B)."""
    model: dict
    """The RodModel keyword arguments (:func:`model_params`: v_r in mm/s, l_r in mm, D_r in 1/s,
    D_t and D_l in mm^2/s, dt in s, the rules)."""
    n_shards: int
    """How many shards (independent simulation jobs) the run is split into."""
    lanes: int
    """Rods (lanes) per shard, simulated side by side, each alone in its chamber."""
    shard_duration_s: float
    """Simulated time of each shard (s), burn-in included."""
    record_interval_s: float
    """Interval between recorded frames (s), a whole multiple of the model's dt."""
    burn_in_s: float | None = None
    """Discarded start of every shard (s): ``analysis.burn_in_s`` (an analysis setting, not part of
    what the shards depend on: ``replicate.scenarios.sim_spec``).  None in a run read from what its
    shards depend on (``spec.json``, a simulation job's params: :meth:`simulated`), which has none."""
    seed: int
    """The config's master seed (each shard's stream also follows from the run's name)."""
    start: str | None = None
    """How the rods start (``replicate.dynamics.STARTS``); None: uniform placement, the default."""

    def as_dict(self) -> dict:
        """The spec dict the plan, the rules and the files carry: the fields in order, ``start`` only
        where it is not the default (so the runs made before it existed keep their keys), ``burn_in_s``
        only where it is set (a run read from :meth:`simulated`'s dict gives that dict back)."""
        d = {f.name: getattr(self, f.name) for f in fields(self)
             if f.name != "start" and not (f.name == "burn_in_s" and self.burn_in_s is None)}
        d["chamber"], d["model"] = dict(self.chamber), dict(self.model)
        if self.start not in (None, DEFAULT_START):
            d["start"] = self.start
        return d

    @classmethod
    def from_dict(cls, d: dict) -> RunSpec:
        """The run of spec dict ``d`` (as :meth:`as_dict` or :meth:`simulated` gives it), its values as
        they are; a key unknown or missing is refused (ValueError naming it)."""
        names = [f.name for f in fields(cls)]
        unknown = [k for k in d if k not in names]
        missing = [k for k in names if k not in ("start", *NOT_SIMULATED) and k not in d]
        if unknown or missing:
            got = "; ".join(
                ([f"unknown key(s) {', '.join(map(repr, unknown))}"] if unknown else [])
                + ([f"missing key(s) {', '.join(map(repr, missing))}"] if missing else [])
            )
            raise ValueError(
                f"run spec {d.get('name')!r}: {got}, allowed: the keys {', '.join(names)} "
                f"({', '.join(('start', *NOT_SIMULATED))} optional)"
            )
        return cls(**d)

    def simulated(self) -> dict:
        """What the run's shards depend on: :meth:`as_dict` without :data:`NOT_SIMULATED` (the content
        of ``spec.json`` beside the shards, and what the shards' cache key stands for)."""
        return {k: v for k, v in self.as_dict().items() if k not in NOT_SIMULATED}


def simulated(spec: dict) -> dict:
    """What the shards of the run of spec dict ``spec`` (:meth:`RunSpec.as_dict`'s, or that without
    :data:`NOT_SIMULATED`) depend on: :meth:`RunSpec.simulated`'s dict, the keys in ``spec``'s order.
    A key unknown or missing is refused (ValueError naming it)."""
    RunSpec.from_dict(spec)
    return {k: v for k, v in spec.items() if k not in NOT_SIMULATED}


def make(
    cfg: dict,
    *,
    name: str,
    chamber: dict,
    Pe: float,
    length_fluctuations: bool,
    n_shards: int,
    duration_s: float,
    record_interval_s: float,
    lanes: int = 1,
    v_r: float | None = None,
    model: dict | None = None,
    start: str | None = None,
) -> RunSpec:
    """The run ``name`` of the validated config ``cfg``: ``n_shards`` shards of ``lanes`` rods each,
    ``duration_s`` long (s, burn-in included), frames every ``record_interval_s`` s, in ``chamber``
    (a chamber spec; a ``name`` key, never part of the run, is left out) at ``Pe``.

    ``model``: the model config section (default: cfg's); ``v_r``: the self-propulsion speed
    (mm/s; default: the section's ``v_r_mm_s``); ``length_fluctuations``: whether the rod's length
    fluctuates (D_l, the length bounds, dt following the length; else neutral values:
    :func:`model_params`); ``start``: how the rods start (None or ``"uniform"``: uniform placement).
    The burn-in and the seed are cfg's."""
    return RunSpec(
        name=name,
        chamber={k: v for k, v in chamber.items() if k != "name"},
        Pe=float(Pe),
        model=model_params(model or cfg["model"], Pe, v_r, length_fluctuations),
        n_shards=int(n_shards),
        lanes=int(lanes),
        shard_duration_s=float(duration_s),
        record_interval_s=float(record_interval_s),
        burn_in_s=float(cfg["analysis"]["burn_in_s"]),
        seed=int(cfg["seed"]),
        start=None if start == DEFAULT_START else start,
    )
