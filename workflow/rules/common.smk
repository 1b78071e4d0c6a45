import math
import os
import re
from pathlib import Path

from snakemake.logging import logger

# Validated once, defaults filled in, before any rule is defined (bad config -> clear error, no job runs).
try:
    CFG = rconfig.load(config)
except rconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None

from replicate import figures, provenance
from replicate import plan as rplan

try:
    PLAN = rplan.plan(CFG)
except rconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None
EXPERIMENTS = PLAN["experiments"]
TARGET_EXPERIMENTS = PLAN["targets"]
#: every figure target, its report section and caption: from the registry (src/replicate/figures)
TARGETS = list(figures.REGISTRY)
CAPTIONS = {t: fig.CAPTION for t, fig in figures.REGISTRY.items()}
REPORT_SECTIONS = {}
for _t, _fig in figures.REGISTRY.items():
    REPORT_SECTIONS.setdefault(_fig.SECTION, []).append(_t)
REPORT_SECTIONS["sensitivity"] = ["sensitivity"]

BASE = Path(workflow.basedir)
SCRIPTS = BASE / "workflow" / "scripts"
FIGURES = BASE / "src" / "replicate" / "figures"


def sources(script, *modules, skip_figures=False):
    """This package's source files that a rule's script imports, transitively, and the given modules
    with what they import: a rule's inputs, so a change to any module it uses reruns it
    (provenance.sources).  The given modules are inputs themselves: the registry loads a figure's
    module by name, which no import statement shows."""
    given = {str(Path(m).resolve()) for m in modules}
    found = sorted(set(provenance.sources(SCRIPTS / script, *modules)) | given)
    if skip_figures:  # a figure's rules depend on its own module, not on the other figures'
        keep = given | set(provenance.sources(*modules))
        found = [f for f in found if not f.startswith(str(FIGURES) + os.sep) or f in keep or f.endswith("__init__.py")]
    return found


KERNEL_SRC = sources("compile_kernels.py")
SIM_SRC = sources("simulate.py")
SIM_BATCH_SRC = sources("simulate_batch.py")
ANALYSIS_SRC = sources("analyse.py")
ANALYSIS_BATCH_SRC = sources("analyse_batch.py")
# A figure module's measure() never draws: the drawing toolbox (plotting.py), which its draw() uses,
# is no input of measure_target, so restyling reruns plots only (tests/test_workflow.py)
MEASURE_SRC = {t: [f for f in sources("measure.py", FIGURES / f"{t}.py", skip_figures=True) if Path(f).name != "plotting.py"] for t in TARGETS}
MOVIES = list(figures.REGISTRY["movies"].MOVIES) if "movies" in figures.REGISTRY else []
REPORT_SRC = sources("report_section.py")
MOVIE_SRC = sources("render_movie.py", FIGURES / "movies.py", skip_figures=True)
PLOT_SRC = {t: sources("plot.py", FIGURES / f"{t}.py", skip_figures=True) + [str(SCRIPTS / "matplotlibrc")] for t in TARGETS}


#: Cluster runtime of simulation jobs (profiles/slurm): ns per rod-step asked for, against 27-60 ns
#: measured on the 2-core machine (README, "Speed"), a margin for a slower node and a busy one
SIM_NS_PER_ROD_STEP = 250.0


def sim_runtime_min(experiments, per_shard=False):
    """Minutes to ask a scheduler for the simulation of ``experiments`` (one shard each if
    ``per_shard``, else all their shards): rod-steps x SIM_NS_PER_ROD_STEP + 1 min for the start,
    at least 5.  Local runs ignore it."""
    steps = 0.0
    for e in experiments:
        spec = EXPERIMENTS[e]
        shards = 1 if per_shard else spec["n_shards"]
        steps += shards * spec["lanes"] * spec["shard_duration_s"] / spec["model"]["dt"]
    return max(5, math.ceil(steps * SIM_NS_PER_ROD_STEP * 1e-9 / 60.0 + 1.0))


def shards_of(experiment):
    spec = EXPERIMENTS[experiment]
    return [f"results/sim/{experiment}/shard{k}.npz" for k in range(spec["n_shards"])]


def target_experiments(target):
    return [e for e in TARGET_EXPERIMENTS[target] if e is not None]


def measure_inputs(wildcards):
    t = wildcards.target
    ins = {"analyses": [f"results/analysis/{e}.npz" for e in target_experiments(t)], "src": MEASURE_SRC[t]}
    if t in PLAN["frames"]:  # trajectories are drawn from the first rod's frames of these runs
        ins["frames"] = [shards_of(e)[0] for e in PLAN["frames"][t]]
    if getattr(figures.REGISTRY[t], "USES_KERNEL", False):  # runs the kernel itself: after the one compilation
        ins["compiled"] = "results/.kernels_compiled"
    return ins


def measure_params(target):
    """Everything a target's measurement depends on: its config, the analysis config, its runs by role."""
    return {
        "target": target,
        "target_config": CFG["targets"].get(target, {}),
        "analysis": CFG["analysis"],
        "model": CFG["model"],
        "roles": PLAN["roles"][target],
        "experiments": {e: EXPERIMENTS[e] for e in target_experiments(target) + PLAN["frames"].get(target, [])},
        "analysed": target_experiments(target),
        "framed": PLAN["frames"].get(target, []),
    }


def target_extra_outputs(target):
    """What a target builds besides its figure and metrics (a module's ``outputs(cfg)``: the movies)."""
    fig = figures.REGISTRY.get(target)  # (the sensitivity section's "target" is no figure module)
    return fig.outputs(CFG) if hasattr(fig, "outputs") else []


def target_outputs(target):
    return [f"results/figures/{target}.png", f"results/figures/{target}.pdf", f"results/metrics/{target}.json"] + target_extra_outputs(target)


SENS = PLAN["sensitivity"]
SENS_SRC = sources("sensitivity_point.py")
SENS_SUMMARY_SRC = sources("sensitivity.py") + [str(SCRIPTS / "matplotlibrc")]
PROTOCOLS = [v for v in SENS["variants"] if v.startswith("protocol_")]
#: variants re-analysing the default runs (one job for all) and variants with runs of their own
SENS_SHARED = [v for v, r in SENS["experiments"].items() if r == SENS["experiments"]["default"]]
SENS_OWN = [v for v in SENS["variants"] if v not in SENS_SHARED]


def sens_experiments(variant):
    roles = SENS["experiments"][variant]
    exps = [roles["main"], roles["dl"], roles["circle"]] + list(roles.get("sweep", []))
    return sorted(set(exps))


def sens_point_params(variant):
    return {
        "name": variant,
        "variant": SENS["variants"][variant],
        "roles": SENS["experiments"][variant],
        "specs": {e: EXPERIMENTS[e] for e in sens_experiments(variant)},
    }


# ---------------------------------------------------------------------- batches (fewer, fatter jobs)
def _users():
    """experiment -> the set of its users: targets, trajectory frames, sensitivity variants."""
    users = {}
    for t in TARGETS:
        for e in target_experiments(t):
            users.setdefault(e, set()).add(("target", t))
    for t, exps in PLAN["frames"].items():
        for e in exps:
            users.setdefault(e, set()).add(("frames", t))
    for v in SENS["variants"]:
        for e in sens_experiments(v):
            users.setdefault(e, set()).add(("sensitivity", v))
    return users


_USERS = _users()
#: A sensitivity variant's runs that nothing else uses are simulated in one job per variant
#: (rule simulate_batch_<variant>); so are a target's small runs (below); every other run has its
#: own simulate_rod job per shard.
SIM_BATCHES = {}
for _v in SENS_OWN:
    _own = [e for e in sens_experiments(_v) if _USERS[e] == {("sensitivity", _v)}]
    if len(_own) > 1:
        SIM_BATCHES[_v] = _own
#: A figure target's small runs that nothing else uses, likewise in one job per target (rule
#: simulate_batch_target_<target>): a simulation job pays ~0.5 s to start (imports, loading the
#: kernel from numba's cache), more than a small run's kernel time.  Small: one shard of at most
#: SMALL_RUN_ROD_STEPS rod-steps (~0.5 s in the kernel).  Same shards as simulate_rod's (run_shard).
SMALL_RUN_ROD_STEPS = 2.0e7


def rod_steps(experiment):
    spec = EXPERIMENTS[experiment]
    return spec["n_shards"] * spec["lanes"] * spec["shard_duration_s"] / spec["model"]["dt"]


for _t in TARGETS:
    _mine = {("target", _t), ("frames", _t)}
    _own = sorted(
        e
        for e in set(target_experiments(_t)) | set(PLAN["frames"].get(_t, []))
        if _USERS[e] <= _mine and EXPERIMENTS[e]["n_shards"] == 1 and rod_steps(e) <= SMALL_RUN_ROD_STEPS
    )
    if len(_own) > 1:
        SIM_BATCHES[f"target_{_t}"] = _own
BATCHED = sorted(e for es in SIM_BATCHES.values() for e in es)
#: Runs of at least this many rod-steps per shard (~4 s in the kernel) are "long": rule
#: simulate_rod_long, started first (workflow/rules/simulate.smk); so are batches this big.
LONG_ROD_STEPS = 1.0e8
LONG = sorted(e for e in EXPERIMENTS if e not in BATCHED and rod_steps(e) / EXPERIMENTS[e]["n_shards"] >= LONG_ROD_STEPS)


def _any_of(names):
    return "(?:" + "|".join(re.escape(e) for e in names) + ")"


#: simulate_rod matches any experiment but the batched and the long ones; simulate_rod_long the long
_NOT_SINGLE = BATCHED + LONG
SINGLE_EXPERIMENT = "(?!{}/)[^/]+".format(_any_of(_NOT_SINGLE)) if _NOT_SINGLE else r"[^/]+"
LONG_EXPERIMENT = _any_of(LONG) if LONG else r"(?!)"


#: The analysed runs of a simulation batch are analysed in one job too, by analyse_batch_<batch>;
#: an analysis job pays the same ~0.5 s start as a simulation job.  Every other run has its own
#: analyse_experiment job.
_ANALYSED = {e for _t in TARGETS for e in target_experiments(_t)}
ANALYSIS_BATCHES = {}
for _v, _exps in SIM_BATCHES.items():
    _own = [e for e in _exps if e in _ANALYSED]
    if len(_own) > 1:
        ANALYSIS_BATCHES[_v] = _own
ANALYSIS_BATCHED = sorted(e for es in ANALYSIS_BATCHES.values() for e in es)
#: analyse_experiment matches any experiment but those
SINGLE_ANALYSIS = r"(?!{}\.npz$)[^/]+".format(_any_of(ANALYSIS_BATCHED)) if ANALYSIS_BATCHED else r"[^/]+"


#: Sensitivity variants with runs of their own, in two jobs (their runs read once per job, the
#: imports paid twice instead of once per variant); the variants of the default runs in one.
#: The re-analysis variants go to two jobs, variants with the same analysis keys (those that
#: differ only in their fits, which share one analysis of each run) to the same job.
def _reanalysis_batches():
    from replicate.analysis import ANALYSIS_KEYS

    groups = {}
    for v in SENS_SHARED:
        key = tuple(str(SENS["variants"][v]["analysis"][k]) for k in ANALYSIS_KEYS)
        groups.setdefault(key, []).append(v)
    # cost of a group ~ one fit per variant + one analysis whose samples scale as 1 / sampling
    # interval (measured: 1-1.5 s per fit, 21 s for the 0.1 s sampling); longest first, each to
    # the lighter job
    cost = lambda g: len(g) + 1.0 / SENS["variants"][g[0]]["analysis"]["sample_interval_s"]  # noqa: E731
    a, b, ca, cb = [], [], 0.0, 0.0
    for g in sorted(groups.values(), key=cost, reverse=True):
        if ca <= cb:
            a, ca = a + g, ca + cost(g)
        else:
            b, cb = b + g, cb + cost(g)
    return a, b


_RA, _RB = _reanalysis_batches()
SENS_BATCHES = {"reanalysis_a": _RA, "reanalysis_b": _RB, "own_a": SENS_OWN[0::2], "own_b": SENS_OWN[1::2]}
SENS_BATCHES = {k: v for k, v in SENS_BATCHES.items() if v}


def sens_batch_shards(batch):
    return sorted({s for v in SENS_BATCHES[batch] for e in sens_experiments(v) for s in shards_of(e)})


# ---------------------------------------------------------------------- damaged shards
def _outdate_damaged_shards():
    """A shard that cannot be trusted (truncated, arrays missing) is named and its mtime set to
    1970, older than its inputs, so that this run rebuilds it and everything built from it.
    (Its mtime alone would make Snakemake trust it; removing it would not do: Snakemake does
    not rebuild a missing intermediate file whose dependants are up to date.)"""
    from replicate import simio

    for e in EXPERIMENTS:
        for path in shards_of(e):
            if os.path.exists(path):
                why = simio.shard_damage(path)
                if why:
                    logger.warning(f"damaged shard {path} ({why}): marked out of date, it will be rebuilt")
                    os.utime(path, (0, 0))


if workflow.is_main_process:
    _outdate_damaged_shards()


onstart:
    # Temporary files a killed job left (SIGKILL runs no cleanup): with the lock held and before
    # any job of this run starts, none of them has a live writer (simio.remove_stale_parts).
    from replicate import simio

    for _f in simio.remove_stale_parts("results") if os.path.isdir("results") else []:
        logger.info(f"removed {_f}, left by an interrupted write")
