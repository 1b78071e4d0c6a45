import json
import math
import os
import re
import sys
from pathlib import Path

from snakemake.logging import logger

# Every scenario of this run (replicate.scenarios): results/ and each named reading, validated once,
# defaults filled in, before any rule is defined (bad config -> clear error, no job runs).
from replicate import batching, figures, provenance
from replicate import checker as rchecker
from replicate import coarse_step as rcoarse
from replicate import readings as rreadings
from replicate import scenarios as rscen
from replicate.readings import record as rrecord

DEFAULT_ROOT = rscen.DEFAULT_ROOT
if workflow.is_main_process and rconfig.config_arg_errors(sys.argv):  # --config scenario=010 as typed
    raise WorkflowError("\n".join(rconfig.config_arg_errors(sys.argv)))
try:
    SCEN = rchecker.resolve_all(config, rconfig.read_yaml(Path(workflow.basedir) / "config.yaml"))
except rconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None
#: declared scenarios whose config cannot build every figure (why), left out of this run's roots;
#: building one (--config scenario=NAME) fails with that reason
UNBUILDABLE = SCEN.unbuildable
CFGS, PLANS = SCEN.cfgs, SCEN.plans
#: the root folder the targets (fig9, all_figures) build: results/ or results/scenarios/<scenario>
ACTIVE = SCEN.active
ROOTS = list(PLANS)
ROOT_RE = "|".join(re.escape(r) for r in ROOTS)
SCENARIO_OF = SCEN.names
CFG = CFGS[ACTIVE]
PLAN = PLANS[ACTIVE]
if workflow.is_main_process and SCEN.overridden:
    logger.warning(rscen.notice(SCEN.overridden))
if workflow.is_main_process and SCEN.announced:
    logger.info("; ".join(SCEN.announced))

#: the shared caches: simulation key -> what its shards depend on; analysis key -> (spec, analysis)
SPECS, ANALYSES, SIMKEY, ANAKEY = {}, {}, {}, {}
for _root, _plan in PLANS.items():
    SIMKEY[_root], ANAKEY[_root] = {}, {}
    for _e, _spec in _plan.experiments.items():
        _k = rscen.sim_key(_spec)
        SPECS.setdefault(_k, rscen.sim_spec(_spec))
        SIMKEY[_root][_e] = _k
        _a = rscen.analysis_key(_spec, CFGS[_root]["analysis"])
        # only what the key stands for (rscen.ANALYSIS_KEYS): a fit setting (bootstrap_resamples) reruns no analysis
        _an = {k: CFGS[_root]["analysis"][k] for k in rscen.ANALYSIS_KEYS}
        ANALYSES.setdefault(_a, {"spec": _spec, "analysis": _an, "sim": _k})
        ANAKEY[_root][_e] = _a
EXPERIMENTS = PLAN.experiments
TARGET_EXPERIMENTS = PLAN.targets
#: every figure target, its report section and caption: from the registry (src/replicate/figures)
TARGETS = list(figures.REGISTRY)
#: the targets all_figures builds, the scorecard scores and the reports show (a target with
#: IN_ALL_FIGURES = False is built only by name: snakemake corner_escapes)
FIGURE_TARGETS = figures.ALL_FIGURES
#: root -> target -> its caption, with the chamber and Pe of that root's runs (figures.caption)
CAPTIONS = {}
for _root, _plan in PLANS.items():
    _conditions = {t: figures.conditions(_plan.roles.get(t, {}), _plan.experiments) for t in TARGETS}
    CAPTIONS[_root] = {t: figures.caption(t, c) for t, c in _conditions.items()}
REPORT_SECTIONS = {}
for _t in FIGURE_TARGETS:
    REPORT_SECTIONS.setdefault(figures.REGISTRY[_t].SECTION, []).append(_t)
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


def shards_of(experiment, root=ACTIVE):
    spec = PLANS[root].experiments[experiment]
    return [f"results/sim/{SIMKEY[root][experiment]}/shard{k}.npz" for k in range(spec["n_shards"])]


def analysis_of(experiment, root=ACTIVE):
    return f"results/analysis/{ANAKEY[root][experiment]}.npz"


def target_experiments(target, root=ACTIVE):
    return [e for e in PLANS[root].targets[target] if e is not None]
