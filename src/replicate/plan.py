"""The experiment plan: every simulation the figure targets and the sensitivity study need.

Built once at parse time from the validated config (``replicate.workflow_plan.build``).  Targets add
generated runs (the fig5 Pe sweep, the fig4e radii, the fig2d chamber sizes, the fig7 trajectories)
through their figure modules' ``runs`` (``replicate.figures``).  A generated run whose *physics*
(chamber and model) equals that of a named one, or of one generated earlier, with frames at least
as fine and at least as much analysed rod-time, reuses it instead of running again: the Pe = 13
square runs feed fig3b, fig3cd, fig5, fig7, fig8 and fig9 once.  Every run the plan generates is
validated like a named experiment before any job starts (:func:`_plan_errors`).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

from . import choices, figures, runspec
from .base import ROOT, RUN_NAME_MAX, ConfigError, differences, merge, multiple, read_yaml, safe_name_error
from .dynamics import RodModel
from .placement import MIN_PLACEMENT_SHARE, placement_share, rod_fits

#: a run's ``record_interval_s`` that follows the configuration it is planned from (issue 52, item 3): frames
#: at ``analysis.sample_interval_s`` and the duration rounded up to a whole number of them, so a figure's own run
#: can be built under every declared scenario without its author knowing their steps and sampling
SAMPLING = "sampling"


# ---------------------------------------------------------------------- experiments
def _physics_key(spec: dict) -> str:
    key = {"chamber": spec["chamber"], "model": spec["model"]}
    if spec.get("start") not in (None, "uniform"):  # a run started at a vertex is other physics
        key["start"] = spec["start"]
    return json.dumps(key, sort_keys=True)


def _statistics(spec: dict) -> tuple[tuple, str]:
    """A run's statistics (its rods and their duration: what its numbers' n and units rest on) and how a
    substitution names them, frames included."""
    rods = spec["n_shards"] * spec["lanes"]
    return (rods, spec["shard_duration_s"]), (f"{rods} rod{'s' if rods != 1 else ''} x {spec['shard_duration_s']:g} s, "
                                              f"frames every {spec['record_interval_s']:g} s")


@dataclass(frozen=True, kw_only=True)
class StudyPlan:
    """The sensitivity study's part of a plan (empty in a named scenario's plan, whose study is not built)."""

    variants: dict = field(default_factory=dict)
    """variant -> what it changes: ``choice``, ``label``, its ``analysis`` section (:func:`sensitivity_variants`)."""
    experiments: dict = field(default_factory=dict)
    """variant -> role (``main``, ``dl``, ``circle``, ``sweep``) -> its run (:func:`sensitivity_experiments`)."""


@dataclass(frozen=True, kw_only=True)
class Plan:
    """Every simulation the targets need and which target uses which (what :func:`plan` returns)."""

    experiments: dict
    """run name -> its spec dict (:meth:`replicate.runspec.RunSpec.as_dict`: chamber, model, shards,
    durations, Pe, seed)."""
    targets: dict
    """target -> the runs it analyses, in its roles' order (None where a run is impossible)."""
    roles: dict
    """target -> role -> run (or a list of runs)."""
    frames: dict
    """target -> the runs whose frames it reads (only the targets that read frames)."""
    sensitivity: StudyPlan = field(default_factory=StudyPlan)
    """The sensitivity study's variants and runs."""
    substitutions: tuple = ()
    """What ``add`` folded (issue 52, item 3): one line per run asked for under one name and served by another run
    of the same physics with other rods or another duration, so with that run's statistics
    (``python -m replicate.checker`` lists the figures' own)."""


def plan(cfg: dict, sensitivity: bool = True, skip_scenarios: tuple = ()) -> Plan:
    """Every simulation the targets need and which target uses which: a :class:`Plan` (its study
    empty without ``sensitivity``: a named scenario's plan, whose sensitivity study is not built).
    ``skip_scenarios``: declared scenarios the study leaves out (those that cannot be built,
    replicate.checker.resolve_all), so that one never blocks results/ through its sensitivity runs.
    """
    out: dict[str, dict] = {}
    by_physics: dict[str, list] = {}
    origins: dict[str, str] = {}  # run -> the config section that asked for it first (error messages)
    asked_by = ["experiments"]
    folded: dict[str, str] = {}  # named experiment -> the run of the same physics it was folded into
    clashes: list[str] = []  # one name asked for with two different settings
    substitutions: list[str] = []  # a run served by another of other statistics (Plan.substitutions)

    def add(name: str, alone: bool = False, **fields) -> str:
        """The run ``name`` with ``fields`` (keywords only: replicate.runspec.make's), added to the plan;
        the name of the run that holds it (an earlier one of the same physics, or ``name``).  ``alone``:
        a run that is neither folded into another of the same physics nor holds one (fig3cd's run
        recorded at every step: its 16 rods are its units, and its rods are too short for a movie).
        ``record_interval_s=plan.SAMPLING`` ("sampling"): frames at the analysis' sampling interval of the config
        being planned (a scenario's own), ``duration_s`` rounded up to whole frames (:data:`SAMPLING`)."""
        # a number formatted with :g may carry an exponent's '+' (D_t x 1e+09), not a name character: dropped
        # (1e+09 -> 1e09; no name that was valid changes)
        name = name.replace("e+", "e")
        if fields.get("record_interval_s") == SAMPLING:  # frames at the analysis' sampling interval, whole frames
            fields["record_interval_s"] = rec = float(cfg["analysis"]["sample_interval_s"])
            fields["duration_s"] = rec * math.ceil(float(fields["duration_s"]) / rec - 1e-9)
        spec = runspec.make(cfg, name=name, **fields).as_dict()
        n_shards, lanes = spec["n_shards"], spec["lanes"]
        duration, record = spec["shard_duration_s"], spec["record_interval_s"]
        key = _physics_key(spec)
        # reuse a run of the same physics whose frames are at least as fine as asked for,
        # with at least as much analysed rod-time (rods x (duration - burn-in)); its rods may
        # be shorter (the sensitivity study's default is the main Pe = 13 run: 16 rods of
        # 12400 s analysed, censoring bias on <tau> ~ 0.1 %)
        burn = spec["burn_in_s"]
        for other in [] if alone else by_physics.get(key, []):
            o = out[other]
            rod_time = o["n_shards"] * o["lanes"] * (o["shard_duration_s"] - burn)
            if multiple(record, o["record_interval_s"]) and rod_time >= n_shards * lanes * (duration - burn) * (
                1 - 1e-9
            ):
                if other != name and _statistics(spec)[0] != _statistics(o)[0]:
                    substitutions.append(f"{asked_by[0]}: run {name!r} ({_statistics(spec)[1]}) is run {other!r} "
                                         f"({_statistics(o)[1]}): the same physics, frames as fine and as much "
                                         "rod-time; its numbers rest on that run's rods")
                return other
        if name in out:  # a name is one run: the same name with other settings is refused, never replaced
            if json.dumps(out[name], sort_keys=True) != json.dumps(spec, sort_keys=True):
                diff = differences(json.loads(json.dumps(out[name])), json.loads(json.dumps(spec)))
                clashes.append(
                    f"run {name!r}: asked for by {origins[name]} and by {asked_by[0]} with other settings "
                    f"(differing: {', '.join(diff[:6])}), allowed: "
                    "distinct run names (rename the experiment, or values that format differently: "
                    "run names use 6 significant digits)"
                )
            return name
        why = safe_name_error(name, f"{asked_by[0]} (the run it generates)", RUN_NAME_MAX)
        if why:
            clashes.append(why)
        out[name] = spec
        if not alone:
            by_physics.setdefault(key, []).append(name)
        origins.setdefault(name, asked_by[0])
        return name

    for name, e in cfg["experiments"].items():
        asked_by[0] = f"experiments.{name}"
        got = add(
            name,
            chamber=cfg["chambers"][e["chamber"]],
            Pe=e["Pe"],
            v_r=e.get("v_r_mm_s"),
            length_fluctuations=e["length_fluctuations"],
            n_shards=e["n_shards"],
            duration_s=e["shard_duration_s"],
            record_interval_s=e["record_interval_s"],
            lanes=e["lanes"],
        )
        if got != name:  # the same physics as an earlier run: a role naming it gets that run
            folded[name] = got

    roles = {}
    for t, fig in figures.REGISTRY.items():
        asked_by[0] = f"targets.{t}"
        roles[t] = {r: ([folded.get(e, e) for e in v] if isinstance(v, (list, tuple)) else folded.get(v, v))
                    for r, v in fig.runs(cfg, add).items()}
    targets = {t: figures.flat(roles[t], fig.ANALYSED) for t, fig in figures.REGISTRY.items()}
    frames = {t: figures.flat(roles[t], fig.FRAMES) for t, fig in figures.REGISTRY.items() if fig.FRAMES}
    asked_by[0] = "sensitivity"
    variants = sensitivity_variants(cfg, skip_scenarios) if sensitivity else {}
    sens = {name: sensitivity_experiments(cfg, name, v, add) for name, v in variants.items()}
    result = Plan(
        experiments=out,
        targets=targets,
        roles=roles,
        frames=frames,
        sensitivity=StudyPlan(variants=variants, experiments=sens),
        substitutions=tuple(dict.fromkeys(substitutions)),
    )
    msgs = clashes + figures.role_errors(cfg, roles, out, folded) + _plan_errors(cfg, result, origins)
    if msgs:
        raise ConfigError("invalid configuration (in the runs it generates):\n  " + "\n  ".join(dict.fromkeys(msgs)))
    return result


#: Memory budget of one simulation job: the frames of one shard (checked before any job starts).
MAX_SHARD_BYTES = 4 * 2**30
#: Memory budget of one analysis job: the frames of all of a run's shards, which it holds at once
#: (analysis.analyse_files); 8 shards x 4096 lanes passed the per-shard budget and asked for 18 GiB.
MAX_RUN_BYTES = 8 * 2**30


def _plan_errors(cfg: dict, plan_: Plan, origins: dict) -> list[str]:
    """Every run the plan generates (targets' sweeps, the sensitivity study, protocols) checked as a
    named experiment is: a valid model, frames a whole number of time steps, a duration a whole
    number of frames and longer than the burn-in, and every sampling interval that analyses it a
    whole number of frames."""

    # the figure targets analyse their runs at the config's sampling interval; a sensitivity
    # variant (or protocol) its own runs at its own (trajectory runs are read as frames only)
    analysed = {e for es in plan_.targets.values() for e in es if e}
    sampling = {e: ({cfg["analysis"]["sample_interval_s"]} if e in analysed else set()) for e in plan_.experiments}
    for name, roles in plan_.sensitivity.experiments.items():
        si = plan_.sensitivity.variants[name]["analysis"]["sample_interval_s"]
        for e in [roles["main"], roles["dl"], roles["circle"]] + list(roles.get("sweep", [])):
            sampling[e].add(si)
    msgs = []
    for e, spec in plan_.experiments.items():
        where = f"run {e!r} (from {origins[e]})"
        try:
            RodModel(**spec["model"]).validate()
        except ValueError as err:
            msgs.append(f"{where}: {err}")
            continue
        l_r = spec["model"]["l_r"]
        if not rod_fits(spec["chamber"], l_r):
            share = placement_share(spec["chamber"], l_r)
            msgs.append(
                f"{where}: a rod of l_r = {l_r:g} mm cannot be placed in its chamber {spec['chamber']} "
                f"(longer than the chamber's diameter, or both ends inside in only {share:.2g} of uniform placements), "
                "allowed: a chamber wider than the rod, "
                f"where at least {MIN_PLACEMENT_SHARE:g} of uniform placements fit"
            )
            continue
        dt, rec, dur = spec["model"]["dt"], spec["record_interval_s"], spec["shard_duration_s"]
        nbytes = (int(dur / rec) + 1) * spec["lanes"] * 5 * 8  # frames of one shard (float64, 5 per rod)
        if nbytes > MAX_SHARD_BYTES:
            msgs.append(
                f"{where}: one shard's frames would take {nbytes / 2**30:.1f} GiB "
                f"({int(dur / rec) + 1} frames x {spec['lanes']} rods), allowed: "
                f"at most {MAX_SHARD_BYTES / 2**30:g} GiB (record less often, shorten or split the shards)"
            )
        elif nbytes * spec["n_shards"] > MAX_RUN_BYTES:
            msgs.append(f"{where}: its {spec['n_shards']} shards' frames, which its analysis reads at once, "
                        f"would take {nbytes * spec['n_shards'] / 2**30:.1f} GiB, allowed: "
                        f"at most {MAX_RUN_BYTES / 2**30:g} GiB (record less often, or fewer or shorter shards)")
        if not multiple(rec, dt):
            msgs.append(f"{where}: record_interval_s = {rec!r} s, allowed: a whole multiple of its dt = {dt!r} s")
        if not multiple(dur, rec):
            msgs.append(
                f"{where}: shard_duration_s = {dur!r} s, allowed: a whole multiple of its record_interval_s = {rec!r} s"
            )
        if dur <= spec["burn_in_s"]:
            msgs.append(
                f"{where}: shard_duration_s = {dur!r} s, allowed: "
                f"longer than analysis.burn_in_s = {spec['burn_in_s']!r} s"
            )
        for si in sorted(sampling[e]):
            if not multiple(si, rec):
                msgs.append(
                    f"{where}: analysed every {si!r} s, allowed: a whole multiple of its record_interval_s = {rec!r} s"
                )
    return msgs


def sensitivity_variants(cfg: dict, skip: tuple = ()) -> dict:
    """The one-choice-at-a-time variants of the sensitivity study (every alternative of ``choices:``,
    replicate.choices) and the declared scenarios at the study's statistics (``protocol_<name>``).

    name -> {"choice": what is varied, "label": its value, "overlay": {model/analysis keys},
    "model": merged model section, "analysis": merged analysis section, "levels_s": fig5's <tau> levels}.
    """
    raw = {"default": ("default", "default", {})}
    for name, what, label, over in choices.sensitivity_variants(cfg):  # every alternative of choices:
        raw[name] = (what, label, over)
    study = cfg["sensitivity"].get("scenarios")
    for name, path in cfg["scenarios"].items():  # the declared scenarios at the study's statistics
        if (study is not None and name not in study) or name in skip:
            continue
        over = read_yaml(ROOT / path) or {}
        raw[f"protocol_{name}"] = ("protocol", name, over)
    out = {}
    for name, (choice, label, over) in raw.items():
        out[name] = {
            "choice": choice,
            "label": label,
            "overlay": over,
            "model": merge(cfg["model"], over.get("model", {})),
            "analysis": merge(cfg["analysis"], over.get("analysis", {})),
            # the <tau> levels whose Pe fig5 reports (the paper's 37 +- 8 s), as the variant's fig5 has them
            "levels_s": list(merge(cfg["targets"]["fig5"], over.get("targets", {}).get("fig5", {}))["levels_s"]),
        }
    return out


def square_model(cfg: dict, m: dict) -> dict:
    """A variant's model as its runs without length fluctuations see it: the keys of the choices that act on
    the D_l run only (replicate.choices.DL_RUN_DIMENSIONS: the length bounds, D_t following l(t)) at the
    default's.  A variant that changes only those keeps the default's frames, so that its runs without length
    fluctuations are the default's (issue 49: one estimate of <tau> and Pe(37 s) per physics, not a second one
    from other runs of the same model)."""
    out = dict(m)
    for dim in choices.DL_RUN_DIMENSIONS:
        c = cfg["choices"].get(dim)
        if c and c["key"].startswith("model."):
            k = c["key"].split(".", 1)[1]
            if k in cfg["model"]:
                out[k] = cfg["model"][k]
    return out


def sensitivity_experiments(cfg: dict, name: str, variant: dict, add) -> dict:
    """Runs of one variant: role -> experiment name (a mini Pe sweep, the D_l run, the circle)."""
    s = cfg["sensitivity"]
    m = variant["model"]
    dt = m["dt_s"]
    si = variant["analysis"]["sample_interval_s"]
    rec = max(s["record_interval_s"], dt)
    fine = si < rec
    if fine:  # sampling finer than the usual frames: a shorter run recorded at that interval
        rec = si
    elif square_model(cfg, m) != cfg["model"] and multiple(si, dt):
        # runs of this variant alone are analysed at its sampling interval only: frames at
        # that interval (the default runs keep the finer frames the sampling variants re-analyse)
        rec = si
    sq = cfg["chambers"].get("square40", {"shape": "square", "size_mm": 40.0})
    # run lengths in whole frames (a coarse reading's frames need not divide the study's 20,000 s;
    # under config.yaml's frames they do, and nothing changes)
    whole = lambda d: d if multiple(d, rec) else rec * math.ceil(d / rec - 1e-9)  # noqa: E731
    dur = whole(s["fine_shard_duration_s"] if fine else s["shard_duration_s"])
    # the variant's runs in the square: its model and frames, the study's shards and rods
    sq_run = dict(chamber=sq, model=m, n_shards=s["n_shards"], lanes=s["lanes"], duration_s=dur, record_interval_s=rec)
    roles = {"main": add(f"sens_{name}_pe{s['Pe_main']:g}", Pe=s["Pe_main"], length_fluctuations=False, **sq_run)}
    if not fine:  # recording every step for a whole sweep would not fit in memory: no crossing then
        roles["sweep"] = [add(f"sens_{name}_pe{pe:g}", Pe=pe, length_fluctuations=False, **sq_run) for pe in s["Pe"]]
    roles["dl"] = add(f"sens_{name}_dl", Pe=s["Pe_main"], length_fluctuations=True, **sq_run)
    circ = cfg["chambers"].get("circle20", {"shape": "circle", "size_mm": 20.0})
    roles["circle"] = add(
        f"sens_{name}_circle",
        chamber=circ,
        Pe=s["circle_Pe"],
        v_r=s["circle_v_r_mm_s"],
        length_fluctuations=False,
        n_shards=s["circle_n_shards"],
        lanes=s["circle_lanes"],
        duration_s=whole(s["circle_shard_duration_s"]),
        record_interval_s=rec,
        model=m,
    )
    return roles
