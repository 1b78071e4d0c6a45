"""The coarse-step family against the time step (target ``coarse_step``).

For three readings fixed before the numbers -- ``slide_excess`` / ``excess`` (the search's example
coarse reading; its two realisations of the head rule take the same steps, tests/test_realisation.py)
and ``slide_excess`` / ``zero_normal`` (per-wall corner normals) under each realisation of the head
rule (``exact``, ``single_correction``) -- <tau> at the Pe of ``coarse_step.Pe`` in the chamber
``coarse_step.chamber``, any exit ending a stay, at the steps of ``coarse_step.dt_s`` (20 steps from 0.1 to
4 s, neighbours 1.21x apart: v_r dt from 0.012 to 0.46 l_r; issue 48).  The rod is config.yaml's ``model:``
(v_r, l_r, D_t, the body rule, the retries; Pe sets D_r, Sec. IV B), with the reading's rule and the scan's
dt in place of the model's; the stays are read with the shared analysis' d_c, burn-in, split of P(tau) and bin
(``analysis:``).  Each (reading, dt) is analysed under the two :data:`SAMPLINGS`: every step, and every whole
multiple of dt nearest ``coarse_step.fixed_sample_s`` (at least one step), a sampling interval that does not
change with dt, so that the effect of the step and that of the sampling are told apart.  Per (reading,
sampling, dt): <tau>(Pe_main) with its rod-bootstrap CI, tau_a and tau_b of Pe_main's stays
(replicate.fits.split_exponential_censored, Fig. 9(c,d)), and the Pe at which <tau> reaches ``level_s`` (Sec.
IV B; linear interpolation in the Pe, CI from the rod-resampled replicates,
replicate.fits.level_crossing_estimate).  Each (reading, dt, Pe) has its own SeedSequence, spawned from the
config's seed, and is simulated once for both samplings; the (reading, dt) pairs run in ``jobs`` processes,
with the same numbers for any ``jobs``.  :func:`window` says at which dt a reading calibrates (the
scorecard's rule on the CIs of <tau>(Pe_main) and Pe(level_s)).  Every number of the design is the config's
(:class:`Scan`, issue 50): a changed ``model.v_r`` reruns the scan with it.
"""
from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

import numpy as np

from . import dynamics, events, fits, geometry, kernel_cache, runspec

READINGS = (
    ("slide_excess / excess", {"sliding": "slide_excess", "wall_rule": "excess", "corner_normal": "vertex",
                               "head_rule_realisation": "exact"}),
    ("slide_excess / zero_normal / exact", {"sliding": "slide_excess", "wall_rule": "zero_normal",
                                            "corner_normal": "per_wall", "head_rule_realisation": "exact"}),
    ("slide_excess / zero_normal / single", {"sliding": "slide_excess", "wall_rule": "zero_normal",
                                             "corner_normal": "per_wall",
                                             "head_rule_realisation": "single_correction"}),
)
#: the two samplings of every (reading, dt): every step, and every whole multiple of dt nearest the fixed interval
SAMPLINGS = ("every step", "every ~{fixed:g} s")


def steps(grid: dict) -> tuple[float, ...]:
    """The scan's time steps (s) from ``coarse_step.dt_s``: ``steps`` from ``low`` to ``high`` in equal ratios,
    4 significant digits."""
    return tuple(float(f"{x:.4g}") for x in np.geomspace(grid["low"], grid["high"], grid["steps"]))


@dataclass(frozen=True)
class Scan:
    """The scan's design, every number from the config (:meth:`from_config`)."""

    model: dict  #: config.yaml's ``model:`` section (the rod; the readings set its rule, the scan its dt)
    chamber: dict  #: the chamber's spec (``chambers.<coarse_step.chamber>``)
    dts: tuple  #: the time steps (s)
    pes: tuple  #: the Peclet numbers of each (reading, dt)
    pe_main: float  #: where <tau>, tau_a and tau_b are reported
    level_s: float  #: the <tau> whose Pe is reported (s)
    fixed_s: float  #: the fixed sampling interval (s)
    d_c: float  #: the corner region's radius (mm)
    burn_in: float  #: the discarded start of every rod (s)
    split_s: float  #: P(tau)'s split into short and long stays (s)
    bin_s: float  #: P(tau)'s bin width (s)
    rods: int
    duration: float  #: per rod after the burn-in (s)
    resamples: int
    seed: int

    @classmethod
    def from_config(cls, cfg: dict) -> "Scan":
        c, a = cfg["coarse_step"], cfg["analysis"]
        return cls(model=cfg["model"], chamber=cfg["chambers"][c["chamber"]], dts=steps(c["dt_s"]),
                   pes=tuple(float(p) for p in c["Pe"]), pe_main=float(c["Pe_main"]), level_s=float(c["level_s"]),
                   fixed_s=float(c["fixed_sample_s"]), d_c=float(a["d_c_mm"]), burn_in=float(a["burn_in_s"]),
                   split_s=float(a["tau_split_s"]), bin_s=float(a["tau_bin_s"]), rods=int(c["rods"]),
                   duration=float(c["duration_s"]), resamples=int(c["resamples"]), seed=int(cfg["seed"]))

    @staticmethod
    def config_part(cfg: dict) -> dict:
        """What :meth:`from_config` reads of ``cfg`` (the rule's params: a change of it, and only of it, reruns
        the scan)."""
        c, a = cfg["coarse_step"], cfg["analysis"]
        return {"seed": cfg["seed"], "model": cfg["model"], "coarse_step": c,
                "chambers": {c["chamber"]: cfg["chambers"][c["chamber"]]},
                "analysis": {k: a[k] for k in ("d_c_mm", "burn_in_s", "tau_split_s", "tau_bin_s")}}

    @property
    def samplings(self) -> tuple[str, str]:
        return SAMPLINGS[0], SAMPLINGS[1].format(fixed=self.fixed_s)

    def rod(self, pe: float, dt: float, rule: dict) -> dynamics.RodModel:
        """The model's rod at Péclet number ``pe`` (D_r = v_r / (Pe l_r), Sec. IV B), step ``dt``, rule ``rule``."""
        return dynamics.RodModel(**runspec.model_params(self.model, pe, None, False)).with_(dt=dt, **rule)


#: the longest run the scan takes per (reading, dt, Pe) (s): ~40 times config.yaml's 20000 s (issue 51: 1e300 s
#: was accepted and failed inside the job)
MAX_DURATION_S = 1.0e6
#: what one process of the scan may hold of one run's frames (bytes): the rods' frames at the finest step,
#: at most BYTES_PER_FRAME each (x, y, heading, the head, a contact flag: ~7 numbers), measured peak 1.3 GB for
#: config.yaml's 32 rods x 20,200 s in two processes
MEMORY_BUDGET_BYTES = 2 * 1024**3
BYTES_PER_FRAME = 64


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``coarse_step:``: a finite duration of whole seconds, at most
    MAX_DURATION_S (each step then takes the whole number of its steps nearest it: the steps are not
    commensurate), a chamber that ``chambers:`` declares, Pe_main among the Pe, steps from low to high, and
    the rods' frames at the finest step within MEMORY_BUDGET_BYTES."""
    import math

    c = cfg.get("coarse_step") or {}
    d, rods = c.get("duration_s", 20_000.0), c.get("rods", 32)
    if not (isinstance(d, (int, float)) and math.isfinite(d) and 0 < d <= MAX_DURATION_S):
        return [f"config key coarse_step.duration_s: got {d!r}, allowed: a finite duration of at most "
                f"{MAX_DURATION_S:g} s"]
    msgs = []
    if float(d) != round(float(d)):
        msgs.append(f"config key coarse_step.duration_s: got {d!r}, allowed: a whole number of seconds (each of the "
                    "scan's steps takes the whole number of its steps nearest it)")
    if c.get("chamber") not in (cfg.get("chambers") or {}):
        msgs.append(f"config key coarse_step.chamber: got {c.get('chamber')!r}, allowed: a chamber of chambers: "
                    f"({', '.join(sorted(cfg.get('chambers') or {}))})")
    if c.get("Pe_main") not in (c.get("Pe") or []):
        msgs.append(f"config key coarse_step.Pe_main: got {c.get('Pe_main')!r}, allowed: one of coarse_step.Pe "
                    f"({c.get('Pe')})")
    grid = c.get("dt_s") or {}
    if not grid.get("low", 0) < grid.get("high", 0):
        msgs.append(f"config key coarse_step.dt_s: got low={grid.get('low')!r}, high={grid.get('high')!r}, allowed: "
                    "low below high")
        return msgs
    frames = math.ceil((float((cfg.get("analysis") or {}).get("burn_in_s", 0.0)) + float(d)) / min(steps(grid)))
    need = rods * frames * BYTES_PER_FRAME
    if need > MEMORY_BUDGET_BYTES:
        msgs.append(f"config key coarse_step: got rods={rods} x duration_s={d!r}, allowed: at most "
                    f"{MEMORY_BUDGET_BYTES / 1024**3:g} GiB of frames per process at dt = {min(steps(grid)):g} s (this "
                    f"asks {need / 1024**3:.3g} GiB: fewer rods or a shorter duration)")
    return msgs


def every(scan: Scan, sampling: str, dt: float) -> int:
    """Frames per sample under ``sampling`` at step ``dt``: 1, or the whole number of steps nearest the fixed
    interval (at least 1)."""
    return 1 if sampling == SAMPLINGS[0] else max(1, int(round(scan.fixed_s / dt)))


def name(label: str, sampling: str) -> str:
    """A reading of the scan: a rule under a sampling."""
    return f"{label}, {sampling}"


def _one(task) -> list[dict]:
    """Both samplings' rows of one (reading, dt): its Pe simulated once."""
    scan, r, j = task
    label, rule = READINGS[r]
    dt = scan.dts[j]
    chamber = geometry.from_spec(scan.chamber)
    T = round((scan.burn_in + scan.duration) / dt) * dt
    per = {s: ([], [], None) for s in scan.samplings}
    for k, pe in enumerate(scan.pes):
        rng = np.random.default_rng(np.random.SeedSequence([scan.seed, 3, r, j, k]))
        run = kernel_cache.call(dynamics.simulate_lanes, chamber, scan.rod(pe, dt, rule), T, rng, scan.rods,
                                record_interval=dt)  # heals a cache
        for s in scan.samplings:
            n = every(scan, s, dt)
            st = events.lane_stays(chamber, run, scan.rods, scan.d_c, scan.burn_in, n)
            est, replicates = fits.survival.stay_mean_and_replicates(*st, unit="s", n_resamples=scan.resamples)
            means, reps, at_main = per[s]
            means.append(est.value)
            reps.append(replicates)
            if pe == scan.pe_main:
                at_main = (est, fits.split_exponential_censored(*st, split=scan.split_s, step=n * dt,
                                                                bin_width=scan.bin_s, n_resamples=scan.resamples))
            per[s] = (means, reps, at_main)
    rows = []
    for s in scan.samplings:
        means, reps, (est, sp) = per[s]
        cross = fits.level_crossing_estimate(np.array(scan.pes), np.array(means), np.array(reps).T, scan.level_s,
                                             units=scan.rods, kind="rods")
        rows.append({"reading": name(label, s), "dt": dt, "sample_s": every(scan, s, dt) * dt, "tau13": est,
                     "tau_a": sp["tau_a"], "tau_b": sp["tau_b"], "pe37": cross, "means": means})
    return rows


def measure(scan: Scan, jobs: int = 1) -> list[dict]:
    """One row per (reading, sampling, dt): Estimates of <tau>(Pe_main), tau_a, tau_b, Pe(level_s), and <tau>
    at every Pe; the (reading, dt) pairs in ``jobs`` processes."""
    tasks = [(scan, r, j) for r in range(len(READINGS)) for j in range(len(scan.dts))]
    if jobs > 1:
        with ProcessPoolExecutor(jobs) as pool:
            done = list(pool.map(_one, tasks))
    else:
        done = [_one(t) for t in tasks]
    return [row for rows in done for row in rows]


def readings(scan: Scan) -> list[str]:
    """The scan's readings: every rule under every sampling."""
    return [name(label, s) for label, _ in READINGS for s in scan.samplings]


def design(scan: Scan) -> dict:
    """What the scan's file says of its design (the drawing's labels; replicate.drawings.coarse_step)."""
    return {"Pe_main": scan.pe_main, "level_s": scan.level_s, "fixed_sample_s": scan.fixed_s, "d_c_mm": scan.d_c,
            "chamber": scan.chamber}


def as_metrics(scan: Scan, rows: list[dict]) -> dict:
    """Metric dicts (replicate.fits.metric) keyed '<quantity>[<reading>, dt=<dt>]'."""
    out = {}
    for r in rows:
        for q, what in (("tau13", f"<tau> at Pe {scan.pe_main:g}"), ("tau_a", f"tau_a at Pe {scan.pe_main:g}"),
                        ("tau_b", f"tau_b at Pe {scan.pe_main:g}"), ("pe37", f"Pe at <tau> = {scan.level_s:g} s")):
            key = f"{q}[{r['reading']}, dt={r['dt']:.6g}]"
            out[key] = fits.metric(r[q], f"{what}, {r['reading']}, dt {r['dt']:.4g} s, sampled every "
                                         f"{r['sample_s']:.4g} s")
    return out


def _inside(m: dict, lo: float, hi: float) -> bool:
    return m.get("ci_low") is not None and m.get("ci_high") is not None and lo <= m["ci_low"] and m["ci_high"] <= hi


def window(scan: Scan, metrics: dict, bands: dict) -> dict:
    """Per reading, the dt at which both calibration claims are reproduced (the whole CI of <tau>(Pe 13)
    and of Pe(37 s) inside the paper's band; ``bands``: 'tau13' and 'pe37' -> (low, high))."""
    out = {}
    for label in readings(scan):
        out[label] = [dt for dt in scan.dts if all(
            _inside(metrics.get(f"{q}[{label}, dt={dt:.6g}]", {}), *bands[q]) for q in ("tau13", "pe37"))]
    return out
