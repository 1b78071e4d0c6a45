"""The workflow's plan: everything the rule files read, built once from the config (issue 50).

:func:`build` takes Snakemake's merged config, the command line and the checkout, validates every
scenario (replicate.checker.resolve_all: a bad config is one ConfigError, before any rule is
defined), plans every root's runs (replicate.plan) and lays out the jobs (replicate.batching), and
returns a frozen :class:`WorkflowPlan`.  ``workflow/rules/common.smk`` builds it as ``P``; the rule
files read its attributes and call its methods, and hold no state of their own (tests/test_workflow_plan.py
reads them).  It is built and tested without Snakemake.

The runs the readings search's checkpoints plan are no state either: :meth:`WorkflowPlan.spec_of`
finds a key among the planned runs, else among those the checkpoints' outputs on disk name
(:func:`checkpoint_specs`, a pure function of those files), so an input function only names files
(:meth:`WorkflowPlan.shard_files`) and registers nothing.
"""
from __future__ import annotations

import json
import os
import re
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

from . import batching, checker, coarse_step, figures, provenance, readings, scenarios, simio
from . import config as rconfig
from .base import ConfigError, config_arg_errors, merge, read_yaml
from .records import record as rrecord

__all__ = ["ConfigError", "WorkflowPlan", "build", "caches", "checkpoint_specs", "rule_orders"]

DEFAULT_ROOT = scenarios.DEFAULT_ROOT
#: the readings search's checkpoint outputs (workflow/rules/readings.smk), and what each holds
#: (replicate.batching.checkpoint_runs: "topup" a list of {run, spec}, "plan" cells with runs.specs)
TOPUP = "results/readings/topup.json"
CALIBRATED = "results/readings/calibrated.json"
MORE = "results/readings/refine_more.json"
LIVE_RECORD = "results/readings/record.json"
CHECKPOINTS = ((TOPUP, "topup"), (CALIBRATED, "plan"), (MORE, "plan"))


def caches(plans: dict, cfgs: dict) -> tuple[dict, dict, dict, dict]:
    """The shared caches of every root's runs: simulation key -> what its shards depend on, analysis
    key -> {spec, analysis, sim}, and root -> run -> simulation / analysis key.  The first root to
    plan a key gives its spec (results/ first)."""
    specs, analyses, simkey, anakey = {}, {}, {}, {}
    for root, plan in plans.items():
        simkey[root], anakey[root] = {}, {}
        for e, spec in plan.experiments.items():
            k = scenarios.sim_key(spec)
            specs.setdefault(k, scenarios.sim_spec(spec))
            simkey[root][e] = k
            a = scenarios.analysis_key(spec, cfgs[root]["analysis"])
            # only what the key stands for (scenarios.ANALYSIS_KEYS): a fit setting reruns no analysis
            an = {k2: cfgs[root]["analysis"][k2] for k2 in scenarios.ANALYSIS_KEYS}
            analyses.setdefault(a, {"spec": spec, "analysis": an, "sim": k})
            anakey[root][e] = a
    return specs, analyses, simkey, anakey


def _keyed(runs: dict) -> dict:
    """Simulation key -> spec of runs given by name."""
    return {scenarios.sim_key(s): scenarios.sim_spec(s) for s in runs.values()}


@lru_cache(maxsize=8)
def _checkpoint_specs(stamp: tuple) -> Mapping:
    out: dict = {}
    for runs in batching.checkpoint_runs(CHECKPOINTS):
        for k, s in _keyed(runs).items():
            out.setdefault(k, s)
    return MappingProxyType(out)


def checkpoint_specs() -> Mapping:
    """Simulation key -> spec of every run the checkpoints' outputs on disk plan (read again when one
    of those files changes)."""
    return _checkpoint_specs(tuple(os.stat(p).st_mtime_ns if os.path.exists(p) else None for p, _ in CHECKPOINTS))


def _read(path: str):
    with open(path) as fh:
        return json.load(fh)


@dataclass(frozen=True, eq=False)
class WorkflowPlan:
    """What one workflow run builds: its roots, runs, analyses, job layout and captions (:func:`build`)."""

    #: the checkout (the Snakefile's folder)
    base: Path
    #: every scenario, validated and planned (replicate.checker.Resolution)
    scen: checker.Resolution
    #: simulation key -> spec: every root's runs, the screening's, and the checkpoints' planned at build
    specs: Mapping
    #: analysis key -> {spec, analysis, sim}: every root's and the sensitivity study's own
    analyses: Mapping
    #: root -> run -> simulation / analysis key
    simkey: Mapping
    anakey: Mapping
    #: which rule makes which key (replicate.batching.Layout)
    layout: batching.Layout
    #: the configuration the readings search's jobs receive, and its screening groups
    readings_cfg: dict
    readings_groups: tuple
    #: root -> target -> caption (figures.caption)
    captions: Mapping
    #: (level, message) for the run to log: the overrides in place, the scenario announced
    notices: tuple

    # ------------------------------------------------------------------ roots and targets
    default_root = DEFAULT_ROOT

    @property
    def active(self) -> str:
        """The root the targets (fig9, all_figures) build: results/ or results/scenarios/<name>."""
        return self.scen.active

    @property
    def cfgs(self) -> dict:
        return self.scen.cfgs

    @property
    def plans(self) -> dict:
        return self.scen.plans

    @property
    def cfg(self) -> dict:
        return self.cfgs[self.active]

    @property
    def roots(self) -> list:
        return list(self.plans)

    @property
    def root_re(self) -> str:
        return "|".join(re.escape(r) for r in self.roots)

    @property
    def scenario_roots_re(self) -> str:
        return "|".join(re.escape(r) for r in self.roots if r != DEFAULT_ROOT) or "(?!)"

    @property
    def scenario_of(self) -> dict:
        return self.scen.names

    @property
    def targets(self) -> list:
        """Every figure target, from the registry (src/replicate/figures)."""
        return list(figures.REGISTRY)

    @property
    def figure_targets(self) -> list:
        """The targets all_figures builds, the scorecard scores and the reports show (IN_ALL_FIGURES)."""
        return list(figures.ALL_FIGURES)

    @property
    def supplement_re(self) -> str:
        """The targets with a supplementary figure (figures.Figure.SUPPLEMENT), as a wildcard constraint."""
        return "|".join(t for t in self.targets if figures.REGISTRY[t].SUPPLEMENT) or "(?!)"

    @staticmethod
    def has_supplement(target: str) -> bool:
        return target in figures.REGISTRY and figures.REGISTRY[target].SUPPLEMENT

    @property
    def movies(self) -> list:
        return list(figures.REGISTRY["movies"].module.MOVIES) if "movies" in figures.REGISTRY else []

    @cached_property
    def scenario_sections(self) -> dict:
        """Report section -> its targets (a scenario's index has no sensitivity section)."""
        out: dict = {}
        for t in self.figure_targets:
            out.setdefault(figures.REGISTRY[t].SECTION, []).append(t)
        return out

    @cached_property
    def report_sections(self) -> dict:
        return dict(self.scenario_sections, sensitivity=["sensitivity"])

    def sections_of(self, root: str) -> dict:
        return self.report_sections if root == DEFAULT_ROOT else self.scenario_sections

    # ------------------------------------------------------------------ runs, shards, analyses
    def spec_of(self, key: str) -> dict:
        """A simulation key's spec: a planned run's, else one the checkpoints' outputs on disk plan."""
        return self.specs[key] if key in self.specs else checkpoint_specs()[key]

    def all_specs(self) -> dict:
        """Every simulation key known now: the planned and the checkpoints' on disk."""
        return {**checkpoint_specs(), **self.specs}

    @property
    def long_keys_re(self) -> str:
        """simulate_rod_long's keys, as its wildcard constraint (replicate.batching's docstring says why)."""
        keys = self.layout.long
        return "(?:" + "|".join(re.escape(k) for k in keys) + ")" if keys else r"(?!)"

    def sim_runtime(self, key: str) -> int:
        """Minutes a cluster is asked for one shard of ``key`` (replicate.batching.runtime_min)."""
        return batching.runtime_min([self.spec_of(key)], per_shard=True)

    def shards_of_key(self, key: str) -> list:
        return [f"results/sim/{key}/shard{k}.npz" for k in range(self.spec_of(key)["n_shards"])]

    def shard_files(self, runs: dict) -> dict:
        """Run name -> its shard files, for runs given by name -> spec (a checkpoint's)."""
        return {e: [f"results/sim/{k}/shard{i}.npz" for i in range(s["n_shards"])]
                for e, s in runs.items() for k in [scenarios.sim_key(s)]}

    def shards_of(self, experiment: str, root: str) -> list:
        return self.shards_of_key(self.simkey[root][experiment])

    def analysis_of(self, experiment: str, root: str) -> str:
        return batching.ANALYSIS_FILE.format(self.anakey[root][experiment])

    def target_experiments(self, target: str, root: str) -> list:
        return [e for e in self.plans[root].targets[target] if e is not None]

    # ------------------------------------------------------------------ sources (a rule's code inputs)
    @property
    def package(self) -> Path:
        return self.base / "src" / "replicate"

    @property
    def scripts(self) -> Path:
        return self.base / "workflow" / "scripts"

    def sources(self, script: str, *modules, skip_figures: bool = False) -> list:
        """This package's source files that a rule's script imports, transitively, and the given modules
        with what they import: a rule's inputs, so a change to any module it uses reruns it
        (provenance.sources).  The given modules are inputs themselves: the registry loads a figure's
        module by name, which no import statement shows.  With ``skip_figures``, a figure's rules depend
        on its own modules, not on the other figures', nor on the registry's list of them
        (figures/registry.py: registering a figure reruns no other figure's jobs)."""
        given = {str(Path(m).resolve()) for m in modules}
        found = sorted(set(provenance.sources(self.scripts / script, *modules)) | given)
        if skip_figures:
            keep = given | set(provenance.sources(*modules))
            rooms = tuple(str(self.package / d) + os.sep for d in ("figures", "drawings"))
            registry = str((self.package / "figures" / "registry.py").resolve())
            found = [f for f in found if (not f.startswith(rooms) or f in keep or f.endswith("__init__.py"))
                     and (f != registry or f in given)]
        return found

    def measure_src(self, target: str) -> list:
        """A figure module measures only; its drawing is an input of its plot job alone."""
        return self.sources("measure.py", self.package / "figures" / f"{target}.py", skip_figures=True)

    def plot_src(self, target: str) -> list:
        drawing = self.package / "drawings" / f"{target}.py"
        return self.sources("plot.py", drawing, skip_figures=True) + [str(self.scripts / "matplotlibrc")]

    def movie_src(self) -> list:
        # the movies' module and the drawing's, whose Plot reads the plot data (replicate.plotdata)
        return self.sources("render_movie.py", self.package / "figures" / "movies.py",
                            self.package / "drawings" / "movies.py", skip_figures=True)

    def study_src(self, script: str, study: str, style: bool = False) -> list:
        """A study's summary job: its script's code and its drawing (figures.STUDIES), and the figures'
        matplotlibrc where ``style``."""
        rc = [str(self.scripts / "matplotlibrc")] if style else []
        return self.sources(script, figures.STUDIES[study].drawing_file()) + rc

    def notebook_src(self, section: str) -> list:
        """A report section's code: its notebook's imports and the report script's."""
        nb = provenance.sources(self.base / "notebooks" / f"{section}.py")
        return sorted(set(nb) | set(self.sources("report_section.py")))

    # ------------------------------------------------------------------ measurements and outputs
    def measure_inputs(self, target: str, root: str) -> dict:
        ins = {"analyses": [self.analysis_of(e, root) for e in self.target_experiments(target, root)],
               "src": self.measure_src(target)}
        if target in self.plans[root].frames:  # trajectories are drawn from the first rod's frames of these runs
            ins["frames"] = [self.shards_of(e, root)[0] for e in self.plans[root].frames[target]]
        if figures.REGISTRY[target].USES_KERNEL:  # runs the kernel itself: after the one compilation
            ins["compiled"] = "results/.kernels_compiled"
        return ins

    @lru_cache(maxsize=None)  # one dict per (target, root): measure_target reads a part per param
    def measure_params(self, target: str, root: str) -> dict:
        """Everything a target's measurement depends on, in parts (workflow/scripts/measure.py's PARTS):
        its config, the analysis config, the model, its runs by role."""
        p, cfg = self.plans[root], self.cfgs[root]
        analysed = self.target_experiments(target, root)
        return {
            "target": target,
            "target_config": cfg["targets"].get(target, {}),
            "analysis": cfg["analysis"],
            "model": cfg["model"],
            "roles": p.roles[target],
            "experiments": {e: p.experiments[e] for e in analysed + p.frames.get(target, [])},
            "analysed": analysed,
            "framed": p.frames.get(target, []),
        }

    def target_extra_outputs(self, target: str, root: str) -> list:
        """What a target builds besides its figure and metrics (a module's ``outputs(cfg, root)``: the movies)."""
        fig = figures.REGISTRY.get(target)  # (the sensitivity section's "target" is no figure module)
        return fig.outputs(self.cfgs[root], root) if fig is not None and fig.outputs is not None else []

    def target_outputs(self, target: str, root: str | None = None) -> list:
        root = root or self.active
        si = [f"{root}/figures/{target}_si.{x}" for x in ("png", "pdf")] if figures.REGISTRY[target].SUPPLEMENT else []
        kept = [f"{root}/{scenarios.OVERRIDES_FILE}"] if root != DEFAULT_ROOT else []  # a scenario keeps its overrides
        return ([f"{root}/figures/{target}.png", f"{root}/figures/{target}.pdf", f"{root}/metrics/{target}.json"]
                + si + self.target_extra_outputs(target, root) + kept)

    def optional_built(self, root: str) -> list:
        """The targets outside all_figures whose metrics ``root`` already has: the scorecard reads them once built."""
        return [t for t in self.targets if t not in self.figure_targets and os.path.exists(f"{root}/metrics/{t}.json")]

    def reading(self, root: str) -> dict:
        """What reading ``root`` holds, for its scorecard and index page (replicate.scenarios)."""
        name = self.scenario_of[root]
        return {
            "scenario": name,
            "overridden": self.scen.overridden if root == DEFAULT_ROOT else [],
            "overlay": scenarios.differences_from_default(self.cfgs[DEFAULT_ROOT], self.cfgs[root]) if name else [],
        }

    def scenario_roots_built(self, root: str) -> list:
        """The named scenarios whose columns the scorecard of ``root`` is asked for (compare_scenarios)."""
        return [scenarios.root(n) for n in self.cfgs[root]["compare_scenarios"]] if root == DEFAULT_ROOT else []

    def overrides_of(self, root: str) -> dict:
        """What a scenario's config changes of results/'s (its folder's overrides.yaml)."""
        return scenarios.overrides_of(self.cfgs[DEFAULT_ROOT], self.cfgs[root])

    def damaged_shards(self) -> list:
        """(path, why) of every shard on disk that cannot be trusted (simio.shard_damage)."""
        out = []
        for key, spec in self.all_specs().items():
            for k, path in enumerate(self.shards_of_key(key)):
                why = simio.shard_damage(path, spec, k) if os.path.exists(path) else None
                if why:
                    out.append((path, why))
        return out

    # ------------------------------------------------------------------ the readings search
    def coarse_step_config(self) -> dict:
        """What the coarse-step scan reads of the config (replicate.coarse_step.Scan.config_part)."""
        return coarse_step.Scan.config_part(self.cfg)

    @property
    def readings_records(self) -> list:
        """The live and the committed readings record (the article reads whichever exist)."""
        return [LIVE_RECORD, str(self.base / "workflow" / "records" / "readings.json")]

    def record_state(self) -> dict:
        """What the record check's outcome depends on beyond its inputs' contents: a commit reruns it."""
        return {"fingerprints": rrecord.fingerprints(self.cfg), "uncommitted": rrecord.uncommitted()}

    @cached_property
    def readings_groups_by_name(self) -> dict:
        return {g["name"]: g for g in self.readings_groups}

    @property
    def readings_groups_re(self) -> str:
        return "|".join(re.escape(g) for g in self.readings_groups_by_name) or "(?!)"

    @staticmethod
    def group_runs(group: dict) -> dict:
        return {e: s for runs in group["runs"] for e, s in runs.items()}

    def readings_screens(self, final: bool = False) -> list:
        sub = "final/" if final else ""
        return [f"results/readings/screen/{sub}{g['name']}.json" for g in self.readings_groups]

    @staticmethod
    def readings_plan(calibrated: str) -> list:
        """The refinement's cells (the checkpoint readings_calibrated's output)."""
        return _read(calibrated)

    @staticmethod
    def readings_topups(topup: str, group: str) -> list:
        """The top-up runs of one screening job's cells (the checkpoint readings_topup's output)."""
        return [t for t in _read(topup) if t["group"] == group]

    def topup_shards(self, topup: str, group: str) -> dict:
        return self.shard_files({t["run"]: t["spec"] for t in self.readings_topups(topup, group)})

    @staticmethod
    def readings_more(more: str) -> dict:
        """The refinement's second round, by cell index (the checkpoint readings_refine_more's output)."""
        return {m["c"]: m for m in _read(more)}

    def readings_round2(self, c: int, calibrated: str, more: str) -> dict:
        """Refined cell ``c`` in its second round: the plan's cell with both rounds' rods, and each run's
        shards of both rounds (the circle's of the first only)."""
        cell, extra = self.readings_plan(calibrated)[c], self.readings_more(more)[c]
        first, second = self.shard_files(cell["runs"]["specs"]), self.shard_files(extra["runs"]["specs"])
        shards = {e: first[e] + second.get(extra["adds_to"].get(e), []) for e in first}
        return {"cell": dict(cell, lanes=cell["lanes"] + extra["extra_lanes"], round=2), "shards": shards}

    def readings_refined(self, calibrated: str, more: str) -> list:
        """The refined rows of every cell: its second round's where it has one."""
        extra = self.readings_more(more)
        n = len(self.readings_plan(calibrated))
        return [f"results/readings/refined{'2' if c in extra else ''}/cell{c}.json" for c in range(n)]


def build(config: dict, basedir, argv: list | tuple = (), config_args: list | tuple = ()) -> WorkflowPlan:
    """The plan of one workflow run: ``config`` is Snakemake's merged config, ``basedir`` the checkout,
    ``argv`` the command line (checked for a --config value YAML misreads; empty in a job's own parse) and
    ``config_args`` its --config pairs as typed (every parse, a job's too: their nested values typed as a
    --configfile types them, config.typed_config_values).  Raises ConfigError, naming the key, the value and what
    is allowed, before anything is planned."""
    base = Path(basedir)
    bad = config_arg_errors(list(argv))
    if bad:
        raise ConfigError("\n".join(bad))
    config = merge(config, rconfig.typed_config_values(config_args))
    scen = checker.resolve_all(config, read_yaml(base / "config.yaml"))
    specs, analyses, simkey, anakey = caches(scen.plans, scen.cfgs)
    cfg = scen.cfgs[scen.active]
    readings_cfg = {k: cfg[k] for k in ("seed", "model", "analysis", "chambers", "readings", "choices", "targets")}
    groups = readings.screening_groups(readings_cfg)
    dt_values = (scen.cfgs[DEFAULT_ROOT]["choices"].get("dt_s") or {}).get("values") or []
    layout = batching.layout(scen.plans, scen.active, DEFAULT_ROOT, list(figures.REGISTRY), simkey, anakey,
                             specs, analyses, groups, dt_values=dt_values)
    analyses.update(layout.sens_new_analyses)  # the sensitivity study's analyses that no root has
    # after the layout (whose one-run lists are the roots' runs): the screening's runs, and those the
    # checkpoints' outputs on disk plan (a cluster job parses the workflow again after a checkpoint)
    for g in groups:
        for k, s in _keyed(WorkflowPlan.group_runs(g)).items():
            specs.setdefault(k, s)
    for k, s in checkpoint_specs().items():
        specs.setdefault(k, s)
    captions = {}
    for root, p in scen.plans.items():
        conditions = {t: figures.conditions(p.roles.get(t, {}), p.experiments) for t in figures.REGISTRY}
        captions[root] = {t: figures.caption(t, c) for t, c in conditions.items()}
    notices = []
    if scen.overridden:
        notices.append(("warning", scenarios.notice(scen.overridden)))
    if scen.announced:
        notices.append(("info", "; ".join(scen.announced)))
    return WorkflowPlan(
        base=base, scen=scen, specs=MappingProxyType(specs), analyses=MappingProxyType(analyses),
        simkey=MappingProxyType(simkey), anakey=MappingProxyType(anakey), layout=layout,
        readings_cfg=readings_cfg, readings_groups=tuple(groups),
        captions=MappingProxyType(captions), notices=tuple(notices),
    )


def rule_orders(rules) -> list:
    """Which rule makes a file, declared: ``ruleorder`` clauses (names, highest first) for the Snakefile.

    ``rules``: the workflow's rules, as Snakemake's ``Rule`` has them: ``name``, ``has_wildcards()``,
    ``is_producer(path)`` (whether the rule can make ``path``) and ``products()`` (the paths a rule
    writes: outputs, log, benchmark).  For each rule with wildcards that could make a file a rule
    without wildcards lists (a one-run rule, whose ``{key}`` matches any key, beside a batch that lists
    its keys one by one: replicate.batching), one clause ranks every such listing rule above it, so
    that the listing rule makes its files by declaration, not by Snakemake's tie-break for pairs no
    clause names ("prefer rule without wildcards", Ruleorder.compare).  Two rules with wildcards are
    ordered by the rule files' own ``ruleorder``, which these clauses leave alone (none names two)."""
    rules = list(rules)
    listing = [(r.name, [str(f) for f in r.products()]) for r in rules if not r.has_wildcards()]
    clauses = []
    for r in rules:
        if r.has_wildcards():
            above = [name for name, files in listing if any(r.is_producer(f) for f in files)]
            if above:
                clauses.append((*above, r.name))
    return clauses


def record_build_files() -> list:
    """What the record_check rule reruns after (the record's build fingerprint)."""
    return [str(f) for f in rrecord.build_files()]
