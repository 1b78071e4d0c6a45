# The rules' input functions and the helpers they share (functions only: a rule file holds rules, so
# that `snakemake --lint` finds no file mixing the two).  Included after jobs.smk.
import functools
import json


# ---------------------------------------------------------------------- measurements (analyse.smk)
def measure_inputs(wildcards):
    t, root = wildcards.target, wildcards.root
    ins = {"analyses": [analysis_of(e, root) for e in target_experiments(t, root)], "src": MEASURE_SRC[t]}
    if t in PLANS[root].frames:  # trajectories are drawn from the first rod's frames of these runs
        ins["frames"] = [shards_of(e, root)[0] for e in PLANS[root].frames[t]]
    if figures.REGISTRY[t].USES_KERNEL:  # runs the kernel itself: after the one compilation
        ins["compiled"] = "results/.kernels_compiled"
    return ins


@functools.lru_cache(maxsize=None)  # one dict per (target, root): measure_target reads a part per param
def measure_params(target, root=ACTIVE):
    """Everything a target's measurement depends on: its config, the analysis config, its runs by role."""
    plan, cfg = PLANS[root], CFGS[root]
    return {
        "target": target,
        "target_config": cfg["targets"].get(target, {}),
        "analysis": cfg["analysis"],
        "model": cfg["model"],
        "roles": plan.roles[target],
        "experiments": {e: plan.experiments[e] for e in target_experiments(target, root) + plan.frames.get(target, [])},
        "analysed": target_experiments(target, root),
        "framed": plan.frames.get(target, []),
    }


# ---------------------------------------------------------------------- figure outputs (figures.smk, Snakefile)
def target_extra_outputs(target, root=ACTIVE):
    """What a target builds besides its figure and metrics (a module's ``outputs(cfg, root)``: the movies)."""
    fig = figures.REGISTRY.get(target)  # (the sensitivity section's "target" is no figure module)
    return fig.outputs(CFGS[root], root) if fig is not None and fig.outputs is not None else []


def optional_built(root):
    """The targets outside all_figures (IN_ALL_FIGURES = False) whose metrics ``root`` already has: the
    scorecard reads them once built (as the article reads the readings summary)."""
    return [t for t in TARGETS if t not in FIGURE_TARGETS and os.path.exists(f"{root}/metrics/{t}.json")]


def target_outputs(target, root=ACTIVE):
    si = [f"{root}/figures/{target}_si.{x}" for x in ("png", "pdf")] if figures.REGISTRY[target].SUPPLEMENT else []
    kept = [f"{root}/{rscen.OVERRIDES_FILE}"] if root != DEFAULT_ROOT else []  # a scenario keeps its overrides
    return (
        [f"{root}/figures/{target}.png", f"{root}/figures/{target}.pdf", f"{root}/metrics/{target}.json"]
        + si
        + target_extra_outputs(target, root)
        + kept
    )


# ---------------------------------------------------------------------- scorecards and index pages (report.smk)
def reading(root):
    """What reading ``root`` holds, for its scorecard and index page (replicate.scenarios)."""
    name = SCENARIO_OF[root]
    return {
        "scenario": name,
        "overridden": SCEN.overridden if root == DEFAULT_ROOT else [],
        "overlay": rscen.differences_from_default(CFGS[DEFAULT_ROOT], CFGS[root]) if name else [],
    }


def scenario_roots_built(root):
    """The named scenarios whose columns the scorecard of ``root`` is asked for (compare_scenarios)."""
    names = CFGS[root]["compare_scenarios"] if root == DEFAULT_ROOT else []
    return [rscen.root(n) for n in names]


# ---------------------------------------------------------------------- damaged shards (simulate.smk)
def outdate_damaged_shards():
    """A shard that cannot be trusted (truncated, arrays missing, written for other physics than
    its run's planned spec: simio.shard_damage) is named and its mtime set to 1970, older than its
    inputs, so that this run rebuilds it and everything built from it.
    (Its mtime alone would make Snakemake trust it; removing it would not do: Snakemake does
    not rebuild a missing intermediate file whose dependants are up to date.)"""
    from replicate import simio

    for key in SPECS:
        for k, path in enumerate(shards_of_key(key)):
            if os.path.exists(path):
                why = simio.shard_damage(path, SPECS[key], k)
                if why:
                    logger.warning(f"damaged shard {path} ({why}): marked out of date, it will be rebuilt")
                    os.utime(path, (0, 0))


# ---------------------------------------------------------------------- the readings search (readings.smk)
def readings_register(specs):
    """Put runs (name -> spec) in the shard cache; returns name -> its shard files."""
    out = {}
    for e, spec in specs.items():
        k = rscen.sim_key(spec)
        SPECS.setdefault(k, rscen.sim_spec(spec))
        out[e] = shards_of_key(k)
    return out


def readings_plan():
    """The refinement's cells (after the checkpoint readings_calibrated), their runs registered."""
    with open(checkpoints.readings_calibrated.get().output[0]) as fh:
        plan = json.load(fh)
    for p in plan:
        readings_register(p["runs"]["specs"])
    return plan


def readings_topups(group):
    """The top-up runs of one screening job's cells (after the checkpoint readings_topup)."""
    with open(checkpoints.readings_topup.get().output[0]) as fh:
        return [t for t in json.load(fh) if t["group"] == group]


def readings_more():
    """The refinement's second round, by cell index (after the checkpoint readings_refine_more)."""
    with open(checkpoints.readings_refine_more.get().output[0]) as fh:
        return {m["c"]: m for m in json.load(fh)}


def readings_round2(c):
    """Refined cell ``c`` in its second round: the plan's cell with both rounds' rods, and each run's
    shards of both rounds (the circle's of the first only)."""
    cell, more = readings_plan()[c], readings_more()[c]
    first = readings_register(cell["runs"]["specs"])
    second = readings_register(more["runs"]["specs"])
    shards = {e: first[e] + second.get(more["adds_to"].get(e), []) for e in first}
    return {"cell": dict(cell, lanes=cell["lanes"] + more["extra_lanes"], round=2), "shards": shards}


def readings_refined():
    """The refined rows of every cell: its second round's where it has one."""
    more = readings_more()
    return [f"results/readings/refined{'2' if c in more else ''}/cell{c}.json" for c in range(len(readings_plan()))]
