import json
import math
import os
import re
from pathlib import Path

from snakemake.logging import logger

# Every scenario of this run (replicate.scenarios): results/ and each named reading, validated once,
# defaults filled in, before any rule is defined (bad config -> clear error, no job runs).
from replicate import batching, figures, provenance
from replicate import readings as rreadings
from replicate import scenarios as rscen

DEFAULT_ROOT = rscen.DEFAULT_ROOT
try:
    SCEN = rconfig.resolve_all(config, rconfig.read_yaml(Path(workflow.basedir) / "config.yaml"))
except rconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None
#: declared scenarios whose config cannot build every figure (why), left out of this run's roots;
#: building one (--config scenario=NAME) fails with that reason
UNBUILDABLE = SCEN["unbuildable"]
CFGS, PLANS = SCEN["cfgs"], SCEN["plans"]
#: the root folder the targets (fig9, all_figures) build: results/ or results/scenarios/<scenario>
ACTIVE = SCEN["active"]
ROOTS = list(PLANS)
ROOT_RE = "|".join(re.escape(r) for r in ROOTS)
SCENARIO_OF = SCEN["names"]
CFG = CFGS[ACTIVE]
PLAN = PLANS[ACTIVE]
if workflow.is_main_process and SCEN["overridden"]:
    logger.warning(rscen.notice(SCEN["overridden"]))

#: the shared caches: simulation key -> what its shards depend on; analysis key -> (spec, analysis)
SPECS, ANALYSES, SIMKEY, ANAKEY = {}, {}, {}, {}
for _root, _plan in PLANS.items():
    SIMKEY[_root], ANAKEY[_root] = {}, {}
    for _e, _spec in _plan["experiments"].items():
        _k = rscen.sim_key(_spec)
        SPECS.setdefault(_k, rscen.sim_spec(_spec))
        SIMKEY[_root][_e] = _k
        _a = rscen.analysis_key(_spec, CFGS[_root]["analysis"])
        ANALYSES.setdefault(_a, {"spec": _spec, "analysis": CFGS[_root]["analysis"], "sim": _k})
        ANAKEY[_root][_e] = _a
EXPERIMENTS = PLAN["experiments"]
TARGET_EXPERIMENTS = PLAN["targets"]
#: every figure target, its report section and caption: from the registry (src/replicate/figures)
TARGETS = list(figures.REGISTRY)
CAPTIONS = {t: fig.CAPTION for t, fig in figures.REGISTRY.items()}
REPORT_SECTIONS = {}
for _t, _fig in figures.REGISTRY.items():
    REPORT_SECTIONS.setdefault(_fig.SECTION, []).append(_t)
#: the sensitivity study is the default reading's (its section is results/'s only)
SCENARIO_SECTIONS = dict(REPORT_SECTIONS)
REPORT_SECTIONS["sensitivity"] = ["sensitivity"]


def sections_of(root):
    return REPORT_SECTIONS if root == DEFAULT_ROOT else SCENARIO_SECTIONS


BASE = Path(workflow.basedir)
SCRIPTS = BASE / "workflow" / "scripts"
FIGURES = BASE / "src" / "replicate" / "figures"
DRAWINGS = BASE / "src" / "replicate" / "drawings"


def sources(script, *modules, skip_figures=False):
    """This package's source files that a rule's script imports, transitively, and the given modules
    with what they import: a rule's inputs, so a change to any module it uses reruns it
    (provenance.sources).  The given modules are inputs themselves: the registry loads a figure's
    module by name, which no import statement shows."""
    given = {str(Path(m).resolve()) for m in modules}
    found = sorted(set(provenance.sources(SCRIPTS / script, *modules)) | given)
    if skip_figures:  # a figure's rules depend on its own modules, not on the other figures'
        keep = given | set(provenance.sources(*modules))
        rooms = tuple(str(d) + os.sep for d in (FIGURES, DRAWINGS))
        found = [f for f in found if not f.startswith(rooms) or f in keep or f.endswith("__init__.py")]
    return found


KERNEL_SRC = sources("compile_kernels.py")
SIM_SRC = sources("simulate.py")
SIM_BATCH_SRC = sources("simulate_batch.py")
ANALYSIS_SRC = sources("analyse.py")
ANALYSIS_BATCH_SRC = sources("analyse_batch.py")
# A figure module (replicate.figures) measures only; its drawing (replicate.drawings) is an input of
# its plot job alone, so restyling reruns plots only (tests/test_workflow.py)
MEASURE_SRC = {t: sources("measure.py", FIGURES / f"{t}.py", skip_figures=True) for t in TARGETS}
MOVIES = list(figures.REGISTRY["movies"].module.MOVIES) if "movies" in figures.REGISTRY else []
REPORT_SRC = sources("report_section.py")
MOVIE_SRC = sources("render_movie.py", FIGURES / "movies.py", skip_figures=True)
PLOT_SRC = {t: sources("plot.py", DRAWINGS / f"{t}.py", skip_figures=True) + [str(SCRIPTS / "matplotlibrc")] for t in TARGETS}


#: Cluster runtime of simulation jobs (profiles/slurm): ns per rod-step asked for, against 27-60 ns
#: measured on the 2-core machine (README, "Speed"), a margin for a slower node and a busy one
SIM_NS_PER_ROD_STEP = 250.0


def sim_runtime_min(keys, per_shard=False):
    """Minutes to ask a scheduler for the simulation of the runs ``keys`` (one shard each if
    ``per_shard``, else all their shards): rod-steps x SIM_NS_PER_ROD_STEP + 1 min for the start,
    at least 5.  Local runs ignore it."""
    steps = 0.0
    for k in keys:
        spec = SPECS[k]
        shards = 1 if per_shard else spec["n_shards"]
        steps += shards * spec["lanes"] * spec["shard_duration_s"] / spec["model"]["dt"]
    return max(5, math.ceil(steps * SIM_NS_PER_ROD_STEP * 1e-9 / 60.0 + 1.0))


def shards_of(experiment, root=ACTIVE):
    spec = PLANS[root]["experiments"][experiment]
    return [f"results/sim/{SIMKEY[root][experiment]}/shard{k}.npz" for k in range(spec["n_shards"])]


def analysis_of(experiment, root=ACTIVE):
    return f"results/analysis/{ANAKEY[root][experiment]}.npz"


def target_experiments(target, root=ACTIVE):
    return [e for e in PLANS[root]["targets"][target] if e is not None]


def measure_inputs(wildcards):
    t, root = wildcards.target, wildcards.root
    ins = {"analyses": [analysis_of(e, root) for e in target_experiments(t, root)], "src": MEASURE_SRC[t]}
    if t in PLANS[root]["frames"]:  # trajectories are drawn from the first rod's frames of these runs
        ins["frames"] = [shards_of(e, root)[0] for e in PLANS[root]["frames"][t]]
    if figures.REGISTRY[t].USES_KERNEL:  # runs the kernel itself: after the one compilation
        ins["compiled"] = "results/.kernels_compiled"
    return ins


def measure_params(target, root=ACTIVE):
    """Everything a target's measurement depends on: its config, the analysis config, its runs by role."""
    plan, cfg = PLANS[root], CFGS[root]
    return {
        "target": target,
        "target_config": cfg["targets"].get(target, {}),
        "analysis": cfg["analysis"],
        "model": cfg["model"],
        "roles": plan["roles"][target],
        "experiments": {e: plan["experiments"][e] for e in target_experiments(target, root) + plan["frames"].get(target, [])},
        "analysed": target_experiments(target, root),
        "framed": plan["frames"].get(target, []),
    }


def target_extra_outputs(target, root=ACTIVE):
    """What a target builds besides its figure and metrics (a module's ``outputs(cfg, root)``: the movies)."""
    fig = figures.REGISTRY.get(target)  # (the sensitivity section's "target" is no figure module)
    return fig.outputs(CFGS[root], root) if fig is not None and fig.outputs is not None else []


def target_outputs(target, root=ACTIVE):
    return [f"{root}/figures/{target}.png", f"{root}/figures/{target}.pdf", f"{root}/metrics/{target}.json"] + target_extra_outputs(target, root)


def reading(root):
    """What reading ``root`` holds, for its scorecard and index page (replicate.scenarios)."""
    name = SCENARIO_OF[root]
    return {
        "scenario": name,
        "overridden": SCEN["overridden"] if root == DEFAULT_ROOT else [],
        "overlay": rscen.differences_from_default(CFGS[DEFAULT_ROOT], CFGS[root]) if name else [],
    }


def scenario_roots_built(root):
    """The named scenarios whose columns the scorecard of ``root`` is asked for (compare_scenarios)."""
    names = CFGS[root]["compare_scenarios"] if root == DEFAULT_ROOT else []
    return [rscen.root(n) for n in names]


SENS = PLANS[DEFAULT_ROOT]["sensitivity"]
SENS_SRC = sources("sensitivity_point.py")
SENS_SUMMARY_SRC = sources("sensitivity.py") + [str(SCRIPTS / "matplotlibrc")]
PROTOCOLS = [v for v in SENS["variants"] if v.startswith("protocol_")]
#: the study's finest time step, against which the default's convergence is judged
_DT_VALUES = (CFGS[DEFAULT_ROOT]["choices"].get("dt_s") or {}).get("values") or []
SENS_FINEST_DT = f"dt{min(_DT_VALUES):g}" if _DT_VALUES else "default"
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
        "specs": {e: PLANS[DEFAULT_ROOT]["experiments"][e] for e in sens_experiments(variant)},
        "analyses": {e: f"results/analysis/{SENS_AKEY[(variant, e)]}.npz" for e in sens_experiments(variant)},
    }


# ---------------------------------------------------------------------- batches (fewer, fatter jobs)
# Decided by replicate.batching from the active root's plan (and the sensitivity study's, when that
# is results/), by run name, then turned into cache keys: a batch rule writes the keyed shards of its runs.
_SENS_RUNS = {v: sens_experiments(v) for v in SENS["variants"]} if ACTIVE == DEFAULT_ROOT else {}
_TARGET_RUNS = {t: target_experiments(t) for t in TARGETS}
SIM_BATCHES = batching.simulation_batches(_TARGET_RUNS, PLAN["frames"], _SENS_RUNS, SENS_OWN if _SENS_RUNS else [], EXPERIMENTS)
rod_steps, LONG_ROD_STEPS = batching.rod_steps, batching.LONG_ROD_STEPS
#: batch -> the cache keys of its runs
SIM_BATCH_KEYS = {b: [SIMKEY[ACTIVE][e] for e in es] for b, es in SIM_BATCHES.items()}
BATCHED = sorted({k for ks in SIM_BATCH_KEYS.values() for k in ks})
LONG = batching.long_keys(SPECS, BATCHED)


def shards_of_key(key):
    return [f"results/sim/{key}/shard{k}.npz" for k in range(SPECS[key]["n_shards"])]


def _any_of(names):
    return "(?:" + "|".join(re.escape(e) for e in names) + ")"


#: simulate_rod matches any key but the batched and the long ones, and the readings search's screening
#: runs (named rd<screening>-..., simulated in batches by workflow/rules/readings.smk); simulate_rod_long the long
_NOT_SINGLE = BATCHED + LONG
_SCREENING = re.escape(rreadings.SCREEN_PREFIX) + r"\d+-"
SINGLE_EXPERIMENT = "(?!{}/)(?!{})[^/]+".format(_any_of(_NOT_SINGLE), _SCREENING) if _NOT_SINGLE else f"(?!{_SCREENING})[^/]+"
LONG_EXPERIMENT = _any_of(LONG) if LONG else r"(?!)"


#: The analysed runs of a simulation batch are analysed in one job too, by analyse_batch_<batch>;
#: every other analysis has its own analyse_experiment job.
ANALYSIS_BATCHES = batching.analysis_batches(SIM_BATCHES, {e for _t in TARGETS for e in target_experiments(_t)}, ANAKEY[ACTIVE])
ANALYSIS_BATCHED = sorted({a for es in ANALYSIS_BATCHES.values() for a in es})
#: The sensitivity study's analyses: each (variant, run) is the run under the variant's analysis
#: choices, keyed like every analysis (shared with any scenario that needs the same).  Those no
#: target uses are made in groups, one job each: the default runs' re-analyses by run (its frames
#: read once for every re-analysis variant), a variant's own runs by variant.
SENS_AKEY = {}
for _v, _variant in SENS["variants"].items():
    for _e in sens_experiments(_v):
        _spec = PLANS[DEFAULT_ROOT]["experiments"][_e]
        _a = rscen.analysis_key(_spec, _variant["analysis"])
        ANALYSES.setdefault(_a, {"spec": _spec, "analysis": _variant["analysis"], "sim": SIMKEY[DEFAULT_ROOT][_e]})
        SENS_AKEY[(_v, _e)] = _a
_ROOT_AKEYS = {ANAKEY[r][e] for r in ROOTS for t in TARGETS for e in target_experiments(t, r)}  # what the figures analyse
#: a run -> its analyses that nothing else makes, in the order of the variants
_BY_RUN = {}
_claimed = set()
for _v in SENS["variants"]:
    for _e in sens_experiments(_v):
        _a = SENS_AKEY[(_v, _e)]
        if _a in _ROOT_AKEYS or _a in _claimed:
            continue
        _BY_RUN.setdefault(("own" if _v in SENS_OWN else "default", _e), []).append(_a)
        _claimed.add(_a)
#: in four jobs (a job pays ~1-2 s to start and read its runs): replicate.batching
SENS_ANALYSIS_GROUPS = batching.sensitivity_analysis_groups(
    _BY_RUN, lambda a: rod_steps(SPECS[ANALYSES[a]["sim"]]) * SPECS[ANALYSES[a]["sim"]]["model"]["dt"] / ANALYSES[a]["analysis"]["sample_interval_s"]
)
#: analyse_experiment matches any analysis key but those made in batches or groups
_NOT_SINGLE_ANALYSIS = sorted(set(ANALYSIS_BATCHED) | _claimed)
SINGLE_ANALYSIS = r"(?!{}\.npz$)[^/]+".format(_any_of(_NOT_SINGLE_ANALYSIS)) if _NOT_SINGLE_ANALYSIS else r"[^/]+"


#: Sensitivity points (fits only: their analyses come from the rules above) in four jobs, the
#: imports paid four times instead of once per variant: the re-analysis variants split by cost (a
#: fit per variant, ~1-1.5 s, its samples scaling as 1 / sampling interval: measured 21 s for the
#: 0.1 s sampling), the variants with runs of their own alternately.
_RA, _RB = batching.two_bins(SENS_SHARED, lambda v: 1.0 + 1.0 / SENS["variants"][v]["analysis"]["sample_interval_s"])
SENS_BATCHES = {"reanalysis_a": _RA, "reanalysis_b": _RB, "own_a": SENS_OWN[0::2], "own_b": SENS_OWN[1::2]}
SENS_BATCHES = {k: v for k, v in SENS_BATCHES.items() if v}


def sens_batch_analyses(batch):
    return sorted({f"results/analysis/{SENS_AKEY[(v, e)]}.npz" for v in SENS_BATCHES[batch] for e in sens_experiments(v)})


# ---------------------------------------------------------------------- damaged shards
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


onstart:
    # Temporary files a killed job left (SIGKILL runs no cleanup): with the lock held and before
    # any job of this run starts, none of them has a live writer (simio.remove_stale_parts).
    from replicate import simio

    for _f in simio.remove_stale_parts("results") if os.path.isdir("results") else []:
        logger.info(f"removed {_f}, left by an interrupted write")
