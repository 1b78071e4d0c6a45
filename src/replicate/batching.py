"""Which runs share a job, which go first, what a cluster is asked for: the workflow's job layout.

A job pays ~0.5 s to start (imports, loading the kernels from numba's cache), more than a small
run's kernel time, so small runs are simulated, and then analysed, several to a job; long runs are
started first.  Every decision here is a pure function of the plans (replicate.plan) and their cache
keys, made once by :func:`layout`: its :class:`Layout` names, per rule, the cache keys that rule
makes, and the rule files read it from the workflow's plan (replicate.workflow_plan) only.
Snakemake's own ``group:`` does not do this: it bundles jobs for a cluster submission, but each
grouped job still starts its own Python process (the cost batching removes).

Which rule makes a file.  The batch rules (``simulate_batch_<b>``, ``analyse_batch_<b>``,
``analyse_sens_<kind>_<a|b>``, ``readings_simulate_<group>``) list their outputs one by one, with no
wildcard; the one-run rules (``simulate_rod``, ``simulate_rod_long``, ``analyse_experiment``) have a
``{key}`` wildcard that matches any key.  Where both can make a file, a ``ruleorder`` clause the
Snakefile declares gives it to the batch (``replicate.workflow_plan.rule_orders``: for each rule with
wildcards, every rule listing a file it could make ranks above it), not Snakemake's tie-break for
pairs no clause names ("prefer rule without wildcards"), and the DAG does not even try the
lower-ranked producer once one strictly above every other can make the file (dag.py,
``is_strictly_higher_ordered``).  So a one-run rule needs no negative look-ahead over the batched
keys, and no input function steers which job makes a file (tests/test_batching.py pins this
behaviour of the pinned Snakemake on a small workflow, with the clause reversed too).
``simulate_rod`` and ``simulate_rod_long`` both have wildcards and the same output pattern, and a
job's rule name (the long runs' higher priority, profiles, benchmarks) must stay: nothing in
Snakemake but a wildcard constraint splits keys between two such rules, so ``simulate_rod_long``'s
``key`` is constrained to :attr:`Layout.long` (a positive alternation of its keys, the one regex
over cache keys left) and ``ruleorder: simulate_rod_long > simulate_rod`` gives it those.

Inputs of the building blocks: ``targets`` (figure -> its analysed runs, None left out),
``frames`` (figure -> runs whose frames it draws), ``sensitivity`` (variant -> its runs; empty where
the study is not planned), ``own`` (the variants with runs of their own), ``experiments`` (run ->
spec), ``simkey`` / ``anakey`` (run -> simulation / analysis cache key), ``specs`` (simulation key
-> spec).
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from types import MappingProxyType
from typing import Mapping

from . import scenarios

#: A small run: one shard of at most this many rod-steps (~0.5 s in the kernel): a target's small
#: runs that nothing else uses are simulated in one job (rule simulate_batch_target_<target>).
SMALL_RUN_ROD_STEPS = 2.0e7
#: A long run: at least this many rod-steps per shard (~4 s in the kernel): rule simulate_rod_long,
#: started first (priority); so are batches this big.
LONG_ROD_STEPS = 1.0e8
#: Cluster runtime of simulation jobs (profiles/slurm): ns per rod-step asked for, against 27-60 ns
#: measured on the 2-core machine (docs/performance.md), a margin for a slower node and a busy one
SIM_NS_PER_ROD_STEP = 250.0
#: an analysis' file (the path grammar: Snakefile)
ANALYSIS_FILE = "results/analysis/{}.npz"


def rod_steps(spec: dict) -> float:
    """Rod-steps of all of a run's shards: the kernel's work."""
    return spec["n_shards"] * spec["lanes"] * spec["shard_duration_s"] / spec["model"]["dt"]


def runtime_min(specs, per_shard: bool = False) -> int:
    """Minutes to ask a scheduler for simulating the runs of ``specs`` (simulation specs; one shard
    each if ``per_shard``, else all their shards): rod-steps x SIM_NS_PER_ROD_STEP + 1 min for the
    start, at least 5.  Local runs ignore it."""
    steps = 0.0
    for spec in specs:
        shards = 1 if per_shard else spec["n_shards"]
        steps += shards * spec["lanes"] * spec["shard_duration_s"] / spec["model"]["dt"]
    return max(5, math.ceil(steps * SIM_NS_PER_ROD_STEP * 1e-9 / 60.0 + 1.0))


def users(targets: dict, frames: dict, sensitivity: dict) -> dict:
    """run -> the set of its users: ("target", t), ("frames", t), ("sensitivity", variant)."""
    out: dict = {}
    for t, exps in targets.items():
        for e in exps:
            out.setdefault(e, set()).add(("target", t))
    for t, exps in frames.items():
        for e in exps:
            out.setdefault(e, set()).add(("frames", t))
    for v, exps in sensitivity.items():
        for e in exps:
            out.setdefault(e, set()).add(("sensitivity", v))
    return out


def simulation_batches(targets: dict, frames: dict, sensitivity: dict, own: list, experiments: dict) -> dict:
    """batch name -> its runs (two or more each): a sensitivity variant's runs that nothing else
    uses (batch ``<variant>``), and a figure's small runs that nothing else uses (``target_<t>``)."""
    who = users(targets, frames, sensitivity)
    out = {}
    for v in own:
        mine = [e for e in sensitivity[v] if who[e] == {("sensitivity", v)}]
        if len(mine) > 1:
            out[v] = mine
    for t in targets:
        allowed = {("target", t), ("frames", t)}
        mine = sorted(
            e
            for e in set(targets[t]) | set(frames.get(t, []))
            if who[e] <= allowed
            and experiments[e]["n_shards"] == 1
            and rod_steps(experiments[e]) <= SMALL_RUN_ROD_STEPS
        )
        if len(mine) > 1:
            out[f"target_{t}"] = mine
    return out


def long_keys(specs: dict, batched) -> list[str]:
    """Simulation keys of the long runs (rule simulate_rod_long), batched ones excepted."""
    batched = set(batched)
    return sorted(
        k for k, spec in specs.items() if k not in batched and rod_steps(spec) / spec["n_shards"] >= LONG_ROD_STEPS
    )


def analysis_batches(sim_batches: dict, analysed, anakey: dict) -> dict:
    """batch -> the analysis keys of its analysed runs (two or more): analysed in one job, like their simulation."""
    analysed = set(analysed)
    out = {}
    for b, exps in sim_batches.items():
        mine = [anakey[e] for e in exps if e in analysed]
        if len(mine) > 1:
            out[b] = mine
    return out


def two_bins(items: list, cost) -> tuple[list, list]:
    """Greedy split of ``items`` into two lists of similar total ``cost(item)``, costliest first
    (each item goes to the lighter list; ties to the first)."""
    bins, load = ([], []), [0.0, 0.0]
    for it in sorted(items, key=cost, reverse=True):
        j = 0 if load[0] <= load[1] else 1
        bins[j].append(it)
        load[j] += cost(it)
    return bins


def sensitivity_analysis_groups(by_run: dict, cost) -> dict:
    """The sensitivity study's analyses that nothing else makes, in up to four jobs.

    ``by_run``: (kind, run) -> its analysis keys, kind "default" (re-analyses of the default runs)
    or "own" (a variant's own runs); ``cost(analysis key)``: its samples (rod-time / sampling
    interval).  Each kind is split in two by cost, a run's analyses kept together so that its
    shards are read once: group ``sens_<kind>_<a|b>`` -> analysis keys.
    """
    out = {}
    for kind in ("default", "own"):
        runs = [(r, keys) for (k, r), keys in by_run.items() if k == kind]
        # python's sort is stable: equal costs keep by_run's order (the variants' order)
        a, b = two_bins(runs, lambda rk: sum(cost(x) for x in rk[1]))
        for name, group in (("a", a), ("b", b)):
            if group:
                out[f"sens_{kind}_{name}"] = [x for _, keys in group for x in keys]
    return out


def _frozen(mapping: dict) -> Mapping:
    """A read-only view of ``mapping`` (its values as given: a rule's params must stay picklable)."""
    return MappingProxyType(dict(mapping))


@dataclass(frozen=True)
class Layout:
    """Which rule makes which cache key, and what its jobs ask for: :func:`layout`'s answer.

    Simulation keys: ``single`` (planned keys of ``simulate_rod``, which also makes the runs the
    readings search's checkpoints plan), ``long`` (``simulate_rod_long``), ``sim_batches`` (batch ->
    its keys: ``simulate_batch_<batch>``, with ``sim_batch_priority`` and ``sim_batch_runtime``, in
    minutes) and ``readings_sims`` (screening group -> its runs' keys: ``readings_simulate_<group>``,
    with ``readings_runtime``).  Analysis keys: ``single_analyses`` (``analyse_experiment``),
    ``analysis_batches`` (``analyse_batch_<batch>``) and ``sens_analysis_groups``
    (``analyse_<group>``).  The sensitivity study: ``sens_variants``, ``sens_shared`` (variants
    re-analysing the default runs), ``sens_own`` (variants with runs of their own),
    ``sens_protocols``, ``sens_runs`` (variant -> its runs), ``sens_akey`` ((variant, run) -> its
    analysis key), ``sens_new_analyses`` (analysis key -> entry: the study's analyses the roots do
    not already have, for the workflow's ANALYSES), ``sens_batches`` (``sensitivity_<batch>`` -> its
    variants), ``sens_batch_analyses`` (batch -> the analysis files its variants read),
    ``sens_points`` (variant -> the params of its point) and ``sens_finest_dt``.
    """

    single: tuple
    long: tuple
    sim_batches: Mapping
    sim_batch_priority: Mapping
    sim_batch_runtime: Mapping
    readings_sims: Mapping
    readings_runtime: Mapping
    single_analyses: tuple
    analysis_batches: Mapping
    sens_analysis_groups: Mapping
    sens_variants: tuple
    sens_shared: tuple
    sens_own: tuple
    sens_protocols: tuple
    sens_runs: Mapping
    sens_akey: Mapping
    sens_new_analyses: Mapping
    sens_batches: Mapping
    sens_batch_analyses: Mapping
    sens_points: Mapping
    sens_finest_dt: str

    def simulation_rules(self) -> dict:
        """rule name -> the simulation keys it makes (the planned ones)."""
        out = {"simulate_rod": self.single, "simulate_rod_long": self.long}
        out.update({f"simulate_batch_{b}": ks for b, ks in self.sim_batches.items()})
        out.update({f"readings_simulate_{g}": ks for g, ks in self.readings_sims.items()})
        return out

    def analysis_rules(self) -> dict:
        """rule name -> the analysis keys it makes."""
        out = {"analyse_experiment": self.single_analyses}
        out.update({f"analyse_batch_{b}": ks for b, ks in self.analysis_batches.items()})
        out.update({f"analyse_{g}": ks for g, ks in self.sens_analysis_groups.items()})
        return out


def _sensitivity(sens, default_exps: dict, default_simkey: dict, analyses: dict) -> dict:
    """The sensitivity study's runs and analyses: each (variant, run) is the run under the variant's
    analysis choices, keyed like every analysis (shared with any scenario that needs the same)."""
    runs, akey, new = {}, {}, {}
    for v, variant in sens.variants.items():
        roles = sens.experiments[v]
        runs[v] = tuple(sorted(set([roles["main"], roles["dl"], roles["circle"]] + list(roles.get("sweep", [])))))
        an = {k: variant["analysis"][k] for k in scenarios.ANALYSIS_KEYS}  # what the key stands for only
        for e in runs[v]:
            a = scenarios.analysis_key(default_exps[e], variant["analysis"])
            if a not in analyses and a not in new:
                new[a] = {"spec": default_exps[e], "analysis": dict(an), "sim": default_simkey[e]}
            akey[(v, e)] = a
    shared = tuple(v for v, r in sens.experiments.items() if r == sens.experiments["default"])
    own = tuple(v for v in sens.variants if v not in shared)
    return {"runs": runs, "akey": akey, "new": new, "shared": shared, "own": own}


def _sensitivity_jobs(sens, s: dict, root_akeys: set, cost) -> dict:
    """The study's analyses that nothing else makes, in groups, one job each (the default runs'
    re-analyses by run, its frames read once for every re-analysis variant; a variant's own runs by
    variant), and its points (fits only) in four jobs, the imports paid four times instead of once
    per variant: the re-analysis variants split by cost (a fit per variant, ~1-1.5 s, its samples
    scaling as 1 / sampling interval: measured 21 s for the 0.1 s sampling), the variants with runs
    of their own alternately."""
    by_run, claimed = {}, set()  # a run -> its analyses that nothing else makes, in the order of the variants
    for v in sens.variants:
        for e in s["runs"][v]:
            a = s["akey"][(v, e)]
            if a in root_akeys or a in claimed:
                continue
            by_run.setdefault(("own" if v in s["own"] else "default", e), []).append(a)
            claimed.add(a)
    groups = sensitivity_analysis_groups(by_run, cost)
    ra, rb = two_bins(list(s["shared"]), lambda v: 1.0 + 1.0 / sens.variants[v]["analysis"]["sample_interval_s"])
    batches = {"reanalysis_a": ra, "reanalysis_b": rb, "own_a": list(s["own"][0::2]), "own_b": list(s["own"][1::2])}
    batches = {k: tuple(v) for k, v in batches.items() if v}
    files = {}
    for b, vs in batches.items():
        files[b] = tuple(sorted({ANALYSIS_FILE.format(s["akey"][(v, e)]) for v in vs for e in s["runs"][v]}))
    groups = {g: tuple(ks) for g, ks in groups.items()}
    return {"groups": groups, "claimed": claimed, "batches": batches, "files": files}


def layout(
    plans: dict,
    active: str,
    default_root: str,
    targets: list,
    simkey: dict,
    anakey: dict,
    specs: dict,
    analyses: dict,
    screening_groups: list,
    dt_values=(),
) -> Layout:
    """The workflow's job layout, from what ``replicate.workflow_plan.build`` resolves: ``plans`` (root ->
    plan, replicate.plan), ``active`` (the root the targets build) and ``default_root`` (results/,
    whose plan holds the sensitivity study), ``targets`` (the figure targets, in the registry's
    order), ``simkey`` / ``anakey`` (root -> run -> simulation / analysis key), ``specs`` (simulation
    key -> its spec, every root's), ``analyses`` (analysis key -> {spec, analysis, sim}, every
    root's), ``screening_groups`` (replicate.readings.screening_groups) and ``dt_values`` (the
    default reading's dt choice values: the study's finest step).  A pure function of them."""
    plan, sens = plans[active], plans[default_root].sensitivity
    default_exps = plans[default_root].experiments
    runs_of = {r: {t: [e for e in plans[r].targets[t] if e is not None] for t in targets} for r in plans}
    s = _sensitivity(sens, default_exps, simkey[default_root], analyses)
    # simulations: the study's runs are batched where results/ is built
    sens_sims = {v: list(s["runs"][v]) for v in sens.variants} if active == default_root else {}
    own = list(s["own"]) if sens_sims else []
    sim_batches = simulation_batches(runs_of[active], plan.frames, sens_sims, own, plan.experiments)
    batch_keys = {b: tuple(simkey[active][e] for e in es) for b, es in sim_batches.items()}
    screen = {g["name"]: [spec for runs in g["runs"] for spec in runs.values()] for g in screening_groups}
    screen_keys = {g: tuple(scenarios.sim_key(x) for x in sp) for g, sp in screen.items()}
    batched = {k for ks in batch_keys.values() for k in ks}
    steps = {b: sum(rod_steps(specs[k]) for k in ks) for b, ks in batch_keys.items()}  # long batches go first too
    taken = batched | {k for ks in screen_keys.values() for k in ks}
    long = tuple(long_keys(specs, taken))
    # analyses: a simulation batch's analysed runs in one job too, the study's own in groups
    all_an = {**analyses, **s["new"]}
    a_batches = analysis_batches(sim_batches, {e for t in targets for e in runs_of[active][t]}, anakey[active])
    root_akeys = {anakey[r][e] for r in plans for t in targets for e in runs_of[r][t]}  # what the figures analyse

    def samples(a):
        sim = specs[all_an[a]["sim"]]
        return rod_steps(sim) * sim["model"]["dt"] / all_an[a]["analysis"]["sample_interval_s"]

    sj = _sensitivity_jobs(sens, s, root_akeys, samples)
    not_single = {a for ks in a_batches.values() for a in ks} | sj["claimed"]
    points = {
        v: {
            "name": v,
            "variant": sens.variants[v],
            "roles": sens.experiments[v],
            "specs": {e: default_exps[e] for e in s["runs"][v]},
            "analyses": {e: ANALYSIS_FILE.format(s["akey"][(v, e)]) for e in s["runs"][v]},
        }
        for v in sens.variants
    }
    return Layout(
        single=tuple(sorted(set(specs) - taken - set(long))),
        long=long,
        sim_batches=_frozen(batch_keys),
        sim_batch_priority=_frozen({b: 10 if steps[b] >= LONG_ROD_STEPS else 5 for b in batch_keys}),
        sim_batch_runtime=_frozen({b: runtime_min([specs[k] for k in ks]) for b, ks in batch_keys.items()}),
        readings_sims=_frozen(screen_keys),
        readings_runtime=_frozen({g: runtime_min([scenarios.sim_spec(x) for x in sp]) for g, sp in screen.items()}),
        single_analyses=tuple(sorted(set(all_an) - not_single)),
        analysis_batches=_frozen({b: tuple(ks) for b, ks in a_batches.items()}),
        sens_analysis_groups=_frozen(sj["groups"]),
        sens_variants=tuple(sens.variants),
        sens_shared=s["shared"],
        sens_own=s["own"],
        sens_protocols=tuple(v for v, variant in sens.variants.items() if variant["choice"] == "protocol"),
        sens_runs=_frozen(s["runs"]),
        sens_akey=_frozen(s["akey"]),
        sens_new_analyses=_frozen(s["new"]),
        sens_batches=_frozen(sj["batches"]),
        sens_batch_analyses=_frozen(sj["files"]),
        sens_points=_frozen(points),
        sens_finest_dt=f"dt{min(dt_values):g}" if dt_values else "default",
    )


def checkpoint_runs(paths) -> list[dict]:
    """The runs that the readings search's checkpoints planned, from those of their outputs that
    exist: a list of {run name: spec}, one per planned unit, in the order of ``paths``.  Read where
    the workflow is parsed again after a checkpoint (a cluster job), so that the runs it planned
    have their keys.  ``paths``: (path, kind) pairs, kind "topup" (readings_topup's list of
    {run, spec}) or "plan" (readings_calibrated's and readings_refine_more's cells, each with
    runs.specs).  The only function here that reads a file."""
    out = []
    for path, kind in paths:
        if not os.path.exists(path):
            continue
        with open(path) as fh:
            items = json.load(fh)
        out.extend([{t["run"]: t["spec"]} for t in items] if kind == "topup" else [p["runs"]["specs"] for p in items])
    return out
