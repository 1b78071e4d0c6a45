"""The coarse-step family against the time step (target ``coarse_step``).

For three readings fixed before the numbers -- ``slide_excess`` / ``excess`` (the search's example
coarse reading; its two realisations of the head rule take the same steps, replicate.dev.realisation)
and ``slide_excess`` / ``zero_normal`` (per-wall corner normals) under each realisation of the head
rule (``exact``, ``single_correction``) -- <tau> at Pe 8, 13, 20 and 30 in the 40 mm square, any exit
ending a stay, d_c 3 mm, at :data:`DTS`: 20 steps from 0.1 to 4 s, neighbours 1.21x apart (v_r dt from
0.012 to 0.46 l_r; issue 48: the 8 steps before were 1.16-2.5x apart).  Each (reading, dt) is analysed
under the two :data:`SAMPLINGS`: every step, and every whole multiple of dt nearest :data:`FIXED_S`
(at least one step), a sampling interval that does not change with dt, so that the effect of the step
and that of the sampling are told apart.  Per (reading, sampling, dt): <tau>(Pe 13) with its
rod-bootstrap CI, tau_a and tau_b of Pe 13's stays (replicate.fits.split_exponential_censored, split
35 s, Fig. 9(c,d)), and the Pe at which <tau> reaches 37 s (Sec. IV B; linear interpolation in the four
Pe, CI from the rod-resampled replicates, replicate.fits.level_crossing_estimate).  Each (reading, dt,
Pe) has its own SeedSequence, spawned from the config's seed, and is simulated once for both samplings;
the (reading, dt) pairs run in ``jobs`` processes, with the same numbers for any ``jobs``.  :func:`window`
says at which dt a reading calibrates (the scorecard's rule on the CIs of <tau>(Pe 13) and Pe(37 s)).
"""
from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor

import numpy as np

from . import dynamics, fits, geometry, kernel_cache
from .dev.realisation import BURN_IN_S, D_C_MM, stays

READINGS = (
    ("slide_excess / excess", {"sliding": "slide_excess", "wall_rule": "excess"}),
    ("slide_excess / zero_normal / exact", {"sliding": "slide_excess", "wall_rule": "zero_normal",
                                            "corner_normal": "per_wall", "head_rule_realisation": "exact"}),
    ("slide_excess / zero_normal / single", {"sliding": "slide_excess", "wall_rule": "zero_normal",
                                             "corner_normal": "per_wall",
                                             "head_rule_realisation": "single_correction"}),
)
#: time steps (s): 20 from 0.1 to 4 s, equal ratios (1.214), 4 significant digits
DTS = tuple(float(f"{x:.4g}") for x in np.geomspace(0.1, 4.0, 20))
#: the fixed sampling interval (s): the paper's longer analysis interval (2.5 s, Sec. III B)
FIXED_S = 2.5
#: the two samplings of every (reading, dt): name -> the sampling interval at step dt
SAMPLINGS = ("every step", f"every ~{FIXED_S:g} s")
PES = (8.0, 13.0, 20.0, 30.0)
PE_MAIN = 13.0  # the paper's Pe (Sec. IV B): where <tau>, tau_a and tau_b are reported
SIDE_MM = 40.0  # the square's side (mm), the paper's chamber (Sec. II)
LEVEL_S = 37.0  # the experiment's <tau> (Sec. IV B)
SPLIT_S = 35.0  # Fig. 9(c, d)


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
    MAX_DURATION_S (each step then takes the whole number of its steps nearest it: the 20 steps are not
    commensurate), and the rods' frames at the finest step within MEMORY_BUDGET_BYTES."""
    import math

    c = cfg.get("coarse_step") or {}
    d, rods = c.get("duration_s", 20_000.0), c.get("rods", 32)
    if not (isinstance(d, (int, float)) and math.isfinite(d) and 0 < d <= MAX_DURATION_S):
        return [f"config key coarse_step.duration_s: got {d!r}, allowed: a finite duration of at most "
                f"{MAX_DURATION_S:g} s"]
    msgs = []
    if float(d) != round(float(d)):
        msgs.append(f"config key coarse_step.duration_s: got {d!r}, allowed: a whole number of seconds (each of the "
                    f"scan's {len(DTS)} steps takes the whole number of its steps nearest it)")
    frames = math.ceil((BURN_IN_S + float(d)) / min(DTS))
    need = rods * frames * BYTES_PER_FRAME
    if need > MEMORY_BUDGET_BYTES:
        msgs.append(f"config key coarse_step: got rods={rods} x duration_s={d!r}, allowed: at most "
                    f"{MEMORY_BUDGET_BYTES / 1024**3:g} GiB of frames per process at dt = {min(DTS):g} s (this asks "
                    f"{need / 1024**3:.3g} GiB: fewer rods or a shorter duration)")
    return msgs


def every(sampling: str, dt: float) -> int:
    """Frames per sample under ``sampling`` at step ``dt``: 1, or the whole number of steps nearest
    FIXED_S (at least 1)."""
    return 1 if sampling == SAMPLINGS[0] else max(1, int(round(FIXED_S / dt)))


def name(label: str, sampling: str) -> str:
    """A reading of the scan: a rule under a sampling."""
    return f"{label}, {sampling}"


def _one(task) -> list[dict]:
    """Both samplings' rows of one (reading, dt): its four Pe simulated once."""
    r, j, rods, duration, resamples, seed = task
    label, rule = READINGS[r]
    dt = DTS[j]
    chamber = geometry.square(SIDE_MM)
    T = round((BURN_IN_S + duration) / dt) * dt
    per = {s: ([], [], None) for s in SAMPLINGS}
    for k, pe in enumerate(PES):
        m = dynamics.RodModel.from_peclet(pe).with_(dt=dt, **rule)
        rng = np.random.default_rng(np.random.SeedSequence([seed, 3, r, j, k]))
        run = kernel_cache.call(dynamics.simulate_lanes, chamber, m, T, rng, rods, record_interval=dt)  # heals a cache
        for s in SAMPLINGS:
            n = every(s, dt)
            st = stays(chamber, run, rods, D_C_MM, BURN_IN_S, n)
            est, replicates = fits.survival.stay_mean_and_replicates(*st, unit="s", n_resamples=resamples)
            means, reps, at13 = per[s]
            means.append(est.value)
            reps.append(replicates)
            if pe == PE_MAIN:
                at13 = (est, fits.split_exponential_censored(*st, split=SPLIT_S, step=n * dt, bin_width=5.0,
                                                             n_resamples=resamples))
            per[s] = (means, reps, at13)
    rows = []
    for s in SAMPLINGS:
        means, reps, (est, sp) = per[s]
        cross = fits.level_crossing_estimate(np.array(PES), np.array(means), np.array(reps).T, LEVEL_S,
                                             units=rods, kind="rods")
        rows.append({"reading": name(label, s), "dt": dt, "sample_s": every(s, dt) * dt, "tau13": est,
                     "tau_a": sp["tau_a"], "tau_b": sp["tau_b"], "pe37": cross, "means": means})
    return rows


def measure(rods: int = 32, duration: float = 20_000.0, resamples: int = 400, seed: int = 36,
            jobs: int = 1) -> list[dict]:
    """One row per (reading, sampling, dt): Estimates of <tau>(Pe 13), tau_a, tau_b, Pe(37 s), and <tau>
    at every Pe; the (reading, dt) pairs in ``jobs`` processes."""
    tasks = [(r, j, rods, duration, resamples, seed) for r in range(len(READINGS)) for j in range(len(DTS))]
    if jobs > 1:
        with ProcessPoolExecutor(jobs) as pool:
            done = list(pool.map(_one, tasks))
    else:
        done = [_one(t) for t in tasks]
    return [row for rows in done for row in rows]


def readings() -> list[str]:
    """The scan's readings: every rule under every sampling."""
    return [name(label, s) for label, _ in READINGS for s in SAMPLINGS]


def as_metrics(rows: list[dict]) -> dict:
    """Metric dicts (replicate.fits.metric) keyed '<quantity>[<reading>, dt=<dt>]'."""
    out = {}
    for r in rows:
        for q, what in (("tau13", "<tau> at Pe 13"), ("tau_a", "tau_a at Pe 13"), ("tau_b", "tau_b at Pe 13"),
                        ("pe37", "Pe at <tau> = 37 s")):
            key = f"{q}[{r['reading']}, dt={r['dt']:.6g}]"
            out[key] = fits.metric(r[q], f"{what}, {r['reading']}, dt {r['dt']:.4g} s, sampled every "
                                         f"{r['sample_s']:.4g} s")
    return out


def _inside(m: dict, lo: float, hi: float) -> bool:
    return m.get("ci_low") is not None and m.get("ci_high") is not None and lo <= m["ci_low"] and m["ci_high"] <= hi


def window(metrics: dict, bands: dict) -> dict:
    """Per reading, the dt at which both calibration claims are reproduced (the whole CI of <tau>(Pe 13)
    and of Pe(37 s) inside the paper's band; ``bands``: 'tau13' and 'pe37' -> (low, high))."""
    out = {}
    for label in readings():
        out[label] = [dt for dt in DTS if all(
            _inside(metrics.get(f"{q}[{label}, dt={dt:.6g}]", {}), *bands[q]) for q in ("tau13", "pe37"))]
    return out
