import os
import re
from pathlib import Path

from snakemake.logging import logger

# Validated once, defaults filled in, before any rule is defined (bad config -> clear error, no job runs).
try:
    CFG = rconfig.load(config)
except rconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None

try:
    PLAN = rconfig.plan(CFG)
except rconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None
EXPERIMENTS = PLAN["experiments"]
TARGET_EXPERIMENTS = PLAN["targets"]
REPORT_SECTIONS = {
    "kinematics": ["fig3b", "fig3cd", "fig4d", "fig4e"],
    "diffusion": ["fig5", "fig6b", "fig7", "fig2d"],
    "corners": ["fig8", "fig9"],
    "sensitivity": ["sensitivity"],
}
#: One caption per figure for `snakemake --report` (what the panel shows; numbers are in the metrics).
CAPTIONS = {
    "fig2d": "Model analogue of Fig. 2(d): area-normalised probability of the head in the corner, boundary and centre regions for l_r/l = 2, 1, 0.5 (Pe = 13). A rigid rod with l_r/l = 2 does not fit in the square.",
    "fig3b": "Fig. 3(b): boundary angle psi_b of the head in contact vs perimeter position s in the 40 mm square at Pe = 13, with Eq. (psib) from each corner (psi_b(0) = 0.01 rad) in both directions; corners dotted.",
    "fig3cd": "Fig. 3(c,d): head and centre velocity along the wall vs sin psi_b, binned means, fits, and the paper's Eq. (linear_eqn) and Eq. (v_c) with v_r = 1.74 mm/s.",
    "fig4d": "Fig. 4(d): psi_b(t) from Eq. (psit) in the R = 20 mm circle for psi_b(0) = 0.01, 0.25, 0.5 psi_o, with the noise-free SPR kernel; converges to psi_o = acos(l_r/2R).",
    "fig4e": "Fig. 4(e): stable angle psi_o vs R/l_r (Eq. Stable angle) with the simulated mean abs(psi_b) at Pe = 9.5 (v_r = 1.25 mm/s) and the paper's simulation (0.6 +- 0.3 rad) and experiment (0.8 +- 0.2 rad).",
    "fig5": "Fig. 5: mean corner trapping time vs Pe in the 40 mm square with 95 % CIs; the experiment's 37 +- 8 s band and the paper's Pe ~ 13; our crossing of 37 s.",
    "fig6b": "Fig. 6(b): 10-minute trajectory of head (blue), centre (red) and tail (green) in the R = 20 mm circle at Pe = 9.5.",
    "fig7": "Fig. 7: 10-minute trajectories in the 40 mm square at high Pe, Pe = 13 and Pe = 1 (the three regimes).",
    "fig8": "Fig. 8(b,c): probability map of abs(psi_b) vs mod(s, l) without and with length fluctuations (D_l = 3.6 mm^2/s), with Eq. (psib).",
    "fig9": "Fig. 9(b,d,e,f): P(psi_c) with Gaussian fits, P(tau) with split exponential fits, tau vs entry angle, and P(psi_c) split at tau = 35 s, with the paper's fits.",
}
TARGETS = ["fig2d", "fig3b", "fig3cd", "fig4d", "fig4e", "fig5", "fig6b", "fig7", "fig8", "fig9"]

BASE = Path(workflow.basedir)
PKG = str(BASE / "src" / "replicate") + "/"
KERNEL_SRC = [PKG + m for m in ("dynamics.py", "geometry.py")]
SIM_SRC = KERNEL_SRC + [PKG + m for m in ("simio.py", "seeds.py")]
ANALYSIS_SRC = [PKG + m for m in ("analysis.py", "observables.py", "events.py", "geometry.py", "simio.py")]
MEASURE_SRC = [PKG + m for m in ("targets.py", "fits.py", "kinematics.py", "observables.py", "geometry.py", "dynamics.py", "simio.py", "config.py")]
PLOT_SRC = [PKG + "plotting.py", PKG + "simio.py"] + [str(BASE / "workflow" / "scripts" / "matplotlibrc")]


def shards_of(experiment):
    spec = EXPERIMENTS[experiment]
    return [f"results/sim/{experiment}/shard{k}.npz" for k in range(spec["n_shards"])]


def target_experiments(target):
    return [e for e in TARGET_EXPERIMENTS[target] if e is not None]


def measure_inputs(wildcards):
    t = wildcards.target
    ins = {"analyses": [f"results/analysis/{e}.npz" for e in target_experiments(t)]}
    if t in PLAN["frames"]:  # trajectories are drawn from the first shard's frames of these runs
        ins["frames"] = [shards_of(e)[0] for e in PLAN["frames"][t]]
    if t == "fig4d":  # runs the noise-free kernel itself: after the one compilation
        ins["compiled"] = "results/.kernels_compiled"
    return ins


def measure_params(target):
    """Everything a target's measurement depends on: its config, the analysis config, its runs."""
    return {
        "target": target,
        "target_config": CFG["targets"].get(target, {}),
        "analysis": CFG["analysis"],
        "model": CFG["model"],
        "experiments": {e: EXPERIMENTS[e] for e in target_experiments(target)},
        "experiment_order": TARGET_EXPERIMENTS[target],
    }


def target_outputs(target):
    return [f"results/figures/{target}.png", f"results/figures/{target}.pdf", f"results/metrics/{target}.json"]


SENS = PLAN["sensitivity"]
SENS_SRC = [PKG + m for m in ("sensitivity.py", "analysis.py", "targets.py", "fits.py", "observables.py", "events.py", "geometry.py", "simio.py")]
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
#: (rule simulate_batch_<variant>); every other run has its own simulate_rod job per shard.
SIM_BATCHES = {}
for _v in SENS_OWN:
    _own = [e for e in sens_experiments(_v) if _USERS[e] == {("sensitivity", _v)}]
    if len(_own) > 1:
        SIM_BATCHES[_v] = _own
BATCHED = sorted(e for es in SIM_BATCHES.values() for e in es)
#: simulate_rod matches any experiment but the batched ones
SINGLE_EXPERIMENT = (r"(?!(?:" + "|".join(re.escape(e) for e in BATCHED) + r")/)[^/]+") if BATCHED else r"[^/]+"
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
