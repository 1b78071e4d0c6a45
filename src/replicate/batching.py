"""Which runs share a job, and which go first: the workflow's job batching (issue 26).

A job pays ~0.5 s to start (imports, loading the kernels from numba's cache), more than a small
run's kernel time, so small runs are simulated, and then analysed, several to a job; long runs are
started first.  Every decision here is a pure function of the plan (replicate.plan) and its cache
keys; ``workflow/rules/jobs.smk`` asks these functions and keeps only the rules' input functions
and wildcard patterns.  Snakemake's own ``group:`` does not do this: it bundles jobs for a cluster
submission, but each grouped job still starts its own Python process (the cost batching removes).

Inputs, as jobs.smk builds them: ``targets`` (figure -> its analysed runs, None left out),
``frames`` (figure -> runs whose frames it draws), ``sensitivity`` (variant -> its runs; empty where
the study is not planned), ``own`` (the variants with runs of their own), ``experiments`` (run ->
spec), ``simkey`` / ``anakey`` (run -> simulation / analysis cache key), ``specs`` (simulation key
-> spec).
"""
from __future__ import annotations

#: A small run: one shard of at most this many rod-steps (~0.5 s in the kernel): a target's small
#: runs that nothing else uses are simulated in one job (rule simulate_batch_target_<target>).
SMALL_RUN_ROD_STEPS = 2.0e7
#: A long run: at least this many rod-steps per shard (~4 s in the kernel): rule simulate_rod_long,
#: started first (priority); so are batches this big.
LONG_ROD_STEPS = 1.0e8


def rod_steps(spec: dict) -> float:
    """Rod-steps of all of a run's shards: the kernel's work."""
    return spec["n_shards"] * spec["lanes"] * spec["shard_duration_s"] / spec["model"]["dt"]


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
