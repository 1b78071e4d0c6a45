"""One module per figure target; this registry is the one list of them.

A figure module holds everything the figure is: its report ``SECTION`` and ``CAPTION``, the runs it
needs by role (``runs(cfg, add)``: fixed roles come from ``targets.<figure>.roles`` in config.yaml,
generated ones -- a Pe sweep, a set of radii -- are planned there with ``add(name, *, chamber, Pe,
length_fluctuations, n_shards, duration_s, record_interval_s, lanes=1, v_r=None, model=None,
start=None)``, keywords only: ``replicate.runspec.make``'s), which roles are analysed and
which are read as frames (``ANALYSED``, ``FRAMES``), ``measure(ctx, analyses, frames)`` (ctx: a
``context.MeasureContext``; analyses and frames by role -> metrics and plot data, the plot data a mapping
of arrays, numbers and ``{tag: array}`` entries that the drawing's ``Plot`` names: ``replicate.plotdata``).
How it is drawn lives apart, in ``replicate.drawings.<target>``, so a restyled panel reruns no measurement. The
Snakefile's targets, the report captions and sections, and the experiment plan all derive from
:data:`REGISTRY`.

Two figures are drawn from a study's results rather than from runs of their own: the readings
search's (``snakemake readings``) and the sensitivity study's two.  They are in the registry too, as
:class:`StudyFigure` records in :data:`STUDIES` (their caption, report section, the rule that draws
them and their drawing in ``replicate.drawings``), so this file lists every figure the workflow
draws.

Adding a figure: a new module here and its drawing in ``replicate.drawings``, one line in
``figures/registry.py`` (:data:`REGISTRY` is made from it; a measure job does not list that file among its inputs,
so registering a figure reruns no other figure's measurement), and (if it needs parameters or runs of its own)
one entry under ``targets:`` in the config; the module's ``CONFIG_SCHEMA`` (a JSON schema of that entry) is then
validated with the rest of the config (docs/development.md, "Adding a figure")."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import MISSING, dataclass, field, fields
from importlib import import_module
from pathlib import Path
from types import ModuleType

from .. import paper, provenance, seeds
from .context import MeasureContext
from .registry import MODULES as _MODULES  # target -> figure module, one line each (figures/registry.py)


@dataclass(frozen=True)
class Figure:
    """The figure contract: every attribute of a figure module the workflow may read.

    Required (a module without one is refused at import, naming the module and the attribute):
    ``SECTION`` (its report page), ``CAPTION``, ``ANALYSED`` and ``FRAMES`` (its roles analysed and
    read as frames), ``runs(cfg, add) -> role -> run(s)`` (``add(name, **keywords)``, the keywords
    ``replicate.runspec.make``'s, returns the run's name) and ``measure(ctx, analyses, frames) ->
    (metrics, plot data)``.  Optional, with the default a module that leaves them out gets: ``PAPER`` (the claim ids
    it measures), ``CONFIG_SCHEMA`` (JSON schema of ``targets.<name>``), ``ROLE_NEEDS`` (what each
    role's run must be: :func:`role_errors`), ``USES_KERNEL`` (its measurement runs the kernel),
    ``FRAMES_ALL_RODS`` (every rod's frames, not the first's), ``outputs(cfg, root)`` (files beyond
    its figure and metrics), ``config_errors(cfg)`` (checks of its section the schema cannot say) and
    ``IN_ALL_FIGURES`` (False: a target built only when asked for by name, left out of all_figures,
    the scorecard, the reports and the scenarios' builds; for studies too long for every build) and
    ``SUPPLEMENT`` (True: its drawing module's ``draw_supplement`` draws a supplementary figure,
    ``<target>_si.png/pdf``, from the same plot data, beside the article figure ``draw`` makes).
    The module itself stays reachable as ``module`` (for names of its own, such as the movies').
    """

    name: str
    module: ModuleType
    SECTION: str
    CAPTION: str
    ANALYSED: tuple
    FRAMES: tuple
    runs: Callable
    measure: Callable
    PAPER: tuple = ()
    CONFIG_SCHEMA: dict | None = None
    ROLE_NEEDS: dict = field(default_factory=dict)
    USES_KERNEL: bool = False
    FRAMES_ALL_RODS: bool = False
    outputs: Callable | None = None
    config_errors: Callable | None = None
    IN_ALL_FIGURES: bool = True
    SUPPLEMENT: bool = False

    @classmethod
    def of(cls, name: str, mod: ModuleType) -> "Figure":
        given = {}
        for f in fields(cls)[2:]:
            if f.name in vars(mod):
                given[f.name] = vars(mod)[f.name]
            elif f.default is MISSING and f.default_factory is MISSING:
                raise TypeError(
                    f"figure module {mod.__name__}: missing {f.name} (the figure contract: replicate.figures.Figure)"
                )
        return cls(name=name, module=mod, **given)


#: target name -> its Figure (the contract's attributes, defaults filled in)
REGISTRY = {name: Figure.of(name, mod) for name, mod in _MODULES.items()}
#: the targets all_figures builds (and the scorecard, the reports and a scenario's build read)
ALL_FIGURES = [name for name, fig in REGISTRY.items() if fig.IN_ALL_FIGURES]


@dataclass(frozen=True)
class StudyFigure:
    """A figure drawn from a study's results (no runs, no ``measure``): its drawing is
    ``replicate.drawings.<drawing>.<draw>``, called by the study's own rule ``rule`` with what the
    study wrote.  ``SECTION`` is the report page that shows it (None: none does)."""

    name: str
    SECTION: str | None
    CAPTION: str
    rule: str
    drawing: str
    draw: str = "draw"

    def drawer(self) -> Callable:
        """The drawing function, imported when the figure is drawn (a measurement imports no drawing)."""
        mod = import_module(f"..drawings.{self.drawing}", __name__)
        if not callable(getattr(mod, self.draw, None)):
            raise TypeError(f"study figure {self.name}: {mod.__name__} has no function {self.draw}")
        return getattr(mod, self.draw)

    def drawing_file(self) -> Path:
        """The drawing's source file (an input of the rule that draws it)."""
        return Path(__file__).resolve().parents[1] / "drawings" / f"{self.drawing}.py"


#: figure name -> the study figure: results/figures/<name>.{png,pdf}
STUDIES = {
    s.name: s
    for s in (
        StudyFigure(
            "readings",
            None,
            "Readings of the paper: (a) every reading of screening 1 by its two calibration numbers, "
            "coloured by time-step class; "
            "(b) each reading's calibration score in screening 1 against screening 2 (fresh streams); "
            "(c) the refined readings' calibration against the held-out claims, with the Pareto front.",
            "readings",
            "readings",
        ),
        StudyFigure(
            "sensitivity",
            "sensitivity",
            "Sensitivity study: each of the paper's key numbers under every one-choice-at-a-time variant "
            "(95 % error bars; grey band: the default; dashed red: the paper).",
            "sensitivity",
            "sensitivity",
        ),
        StudyFigure(
            "coarse_step",
            None,
            "The coarse-step family against dt (replicate.coarse_step): <tau>(Pe 13), Pe(37 s), tau_a and tau_b "
            "for three readings fixed before the numbers, sampled every step, any exit ending a stay, d_c 3 mm, "
            "with the paper's bands (its value +- the scorecard's tolerance).",
            "coarse_step",
            "coarse_step",
        ),
        StudyFigure(
            "sensitivity_dt",
            "sensitivity",
            "Convergence in the time step: the key numbers against dt, the default's dt marked.",
            "sensitivity_dt",
            "sensitivity",
            "draw_dt",
        ),
    )
}
_clash = set(STUDIES) & set(REGISTRY)
if _clash:
    raise TypeError(f"figure names {sorted(_clash)}: both a figure target and a study figure")


def figure(target: str) -> Figure:
    """The figure record (:class:`Figure`) of ``target``; a ValueError naming the targets if there is none."""
    if target not in REGISTRY:
        raise ValueError(f"target: got {target!r}, allowed: {sorted(REGISTRY)}")
    return REGISTRY[target]


def config_errors(cfg: dict) -> list[str]:
    """Every figure's own checks of its ``targets.<name>`` entry, beyond its schema (a module's
    optional ``config_errors(cfg) -> list[str]``): each feature validates its own section."""
    return [m for fig in REGISTRY.values() if fig.config_errors is not None for m in fig.config_errors(cfg)]


def role_errors(cfg: dict, roles: dict, experiments: dict, folded: dict | None = None) -> list[str]:
    """Every role whose run is not what its figure needs (a module's optional ``ROLE_NEEDS``: role ->
    ``shape`` (the chamber shapes allowed), ``length_fluctuations`` (True or False), ``outlasts``
    (a key of ``targets.<figure>`` whose duration the run's rods must outlast after the burn-in)).
    ``folded``: experiment name -> the run of the same physics it was folded into (named in the message)."""
    msgs = []
    into: dict = {}
    for user, run in (folded or {}).items():
        into.setdefault(run, []).append(user)
    for t, fig in REGISTRY.items():
        for role, need in fig.ROLE_NEEDS.items():
            names = roles.get(t, {}).get(role)
            for name in names if isinstance(names, (list, tuple)) else [names]:
                spec = experiments.get(name) if name is not None else None
                if spec is None:
                    continue
                where = (
                    f"config key targets.{t}.roles.{role}"
                    if name in cfg["experiments"]
                    else f"run {name!r} of targets.{t} ({role})"
                )
                shown = repr(name) + (
                    f" (the run {', '.join(map(repr, into[name]))} was folded into: the same physics)"
                    if name in into
                    else ""
                )
                shape = spec["chamber"]["shape"]
                if "shape" in need and shape not in need["shape"]:
                    ch = (cfg["experiments"].get(name) or {}).get("chamber")
                    whose = f" (its chamber chambers.{ch}.shape is {shape})" if isinstance(ch, str) else ""
                    msgs.append(
                        f"{where}: got {shown}, a run in a {shape} chamber{whose}, "
                        f"allowed: a run in a {' or '.join(need['shape'])} chamber (what {t} measures)"
                    )
                fluct = spec["model"]["D_l"] > 0
                if "length_fluctuations" in need and fluct != need["length_fluctuations"]:
                    msgs.append(
                        f"{where}: got {shown}, a run {'with' if fluct else 'without'} length fluctuations, "
                        f"allowed: a run {'with' if need['length_fluctuations'] else 'without'} them"
                    )
                if "outlasts" in need:
                    want = cfg["targets"][t][need["outlasts"]]
                    have = spec["shard_duration_s"] - spec["burn_in_s"]
                    if want > have * (1 + 1e-9):
                        msgs.append(
                            f"config key targets.{t}.{need['outlasts']}: got {want!r} s, "
                            f"allowed: at most the {have:g} s that the run {name!r} records after the burn-in "
                            "(its shard_duration_s minus analysis.burn_in_s)"
                        )
    return msgs


def flat(roles: dict, which) -> list:
    """Experiment names of the roles ``which``, in that order (lists flattened, None kept)."""
    out = []
    for r in which:
        v = roles[r]
        out += list(v) if isinstance(v, (list, tuple)) else [v]
    return out


def by_role(roles: dict, which, loaded: dict) -> dict:
    """role -> loaded object (or list of them) for the roles ``which``; ``loaded``: name -> object."""
    out = {}
    for r in which:
        v = roles[r]
        out[r] = [loaded[e] if e is not None else None for e in v] if isinstance(v, (list, tuple)) else loaded[v]
    return out


def _frame_seed(name: str, spec: dict) -> dict:
    ss = seeds.shard_seed(spec, 0)
    return {"experiment": name, "shard": 0, "entropy": ss.entropy, "spawn_key": list(ss.spawn_key)}


def measure(target: str, params: dict, analyses: dict, frames: dict) -> tuple[dict, dict]:
    """Metrics JSON and plot data of ``target``: ``analyses`` and ``frames`` map experiment names to
    what was loaded; the figure sees them by role."""
    fig = figure(target)
    roles = params["roles"]
    ctx = MeasureContext(**params)
    m, plot = fig.measure(ctx, by_role(roles, fig.ANALYSED, analyses), by_role(roles, fig.FRAMES, frames))
    order = [e for e in flat(roles, fig.ANALYSED) if e]
    ordered = {e: analyses[e] for e in order}
    out = {
        "target": target,
        "config_hash": provenance.digest(params),
        "git_commit": provenance.git_commit(),
        "package": str(Path(provenance.PACKAGE)),  # the code that ran (its checkout's commit above)
        "roles": roles,
        "experiments": order,
        # the analysed runs' streams (from their shards), then those of runs read as frames only
        # (the first rod of shard 0: the stream seeds.shard_seed gives it)
        "seeds": provenance.seeds_of(ordered)
        + [
            _frame_seed(e, params["experiments"][e])
            for e in flat(roles, fig.FRAMES)
            if e and e not in ordered and e in params.get("experiments", {})
        ],
        "counters": provenance.counters_of(ordered),
        "conditions": conditions(roles, params.get("experiments", {})),
        "analysis": params["analysis"],
        "paper": {i: fig_paper_entry(i) for i in fig.PAPER},
        "metrics": m,
    }
    return out, plot


def run_conditions(spec: dict) -> dict:
    """What a paper's claim may be conditioned on, of one run: its chamber's shape and size (mm), Pe
    and D_l (mm^2/s) (replicate.scorecard.unmet compares them with the claim's)."""
    ch = spec.get("chamber") or {}
    return {"shape": ch.get("shape"), "size_mm": ch.get("size_mm"), "Pe": spec.get("Pe"),
            "D_l": (spec.get("model") or {}).get("D_l")}


def conditions(roles: dict, experiments: dict) -> dict:
    """role -> the conditions of each of its runs (a list, None where a role's slot has no run)."""
    out = {}
    for r, v in roles.items():
        names = v if isinstance(v, (list, tuple)) else [v]
        out[r] = [run_conditions(experiments[e]) if e in experiments else None for e in names]
    return out


#: the fields a CAPTION may hold, and the paper's value each takes where the target has no such run
CAPTION_FIELDS = {"square_mm": 40.0, "circle_mm": 20.0, "Pe": 13.0}


def caption(target: str, runs: dict | None = None) -> str:
    """``target``'s CAPTION with its fields filled from its runs (``runs``: role -> the conditions of
    each run, :func:`conditions`, as the metrics JSON carries them): the size of its first square
    and circle and the Pe of its first run, so a caption says the chamber the run has, not the paper's."""
    fields = dict(CAPTION_FIELDS)
    first = [r for rs in (runs or {}).values() for r in rs or [] if r]
    for shape in ("square", "circle"):
        size = next((r["size_mm"] for r in first if r.get("shape") == shape and r.get("size_mm")), None)
        if size is not None:
            fields[f"{shape}_mm"] = size
    if first and first[0].get("Pe") is not None:
        fields["Pe"] = first[0]["Pe"]
    return figure(target).CAPTION.format_map({k: f"{v:g}" for k, v in fields.items()})


def heading(target: str) -> str:
    """A figure's name as a reader knows it ("Fig. 2(d), model analogue", "Fig. 7", "Polygon (L-shaped)
    chamber"): its caption up to the first colon, the words before a parenthesis or comma when that
    is over 60 characters; for headings and thumbnails, where the target id ("fig2d") means nothing to a reader."""
    cap = (REGISTRY[target].CAPTION if target in REGISTRY else STUDIES[target].CAPTION).split(":")[0]
    if cap.startswith("Model analogue of "):
        cap = cap[len("Model analogue of "):] + ", model analogue"
    if cap.count("(") > cap.count(")"):  # a parenthesis the colon cut: drop it
        cap = cap.rsplit(" (", 1)[0]
    if len(cap) > 60:  # the longest of its leads before a parenthesis or a comma that fits
        cap = max((c for c in (cap.split(" (")[0], cap.split(", ")[0]) if len(c) <= 60), key=len, default=cap[:60])
    return cap


def fig_paper_entry(id_: str) -> dict:

    e = paper.entry(id_)
    return {"value": e["paper"], "unit": e.get("unit", ""), "what": e["description"]}
