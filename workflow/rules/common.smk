import sys
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir) / "src"))  # the package, also without pip install -e

from replicate import config as rconfig

# Validated once, defaults filled in, before any rule is defined (bad config -> clear error, no job runs).
try:
    CFG = rconfig.load(config)
except rconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None

PLAN = rconfig.plan(CFG)
EXPERIMENTS = PLAN["experiments"]
TARGET_EXPERIMENTS = PLAN["targets"]
REPORT_SECTIONS = {
    "kinematics": ["fig3b", "fig3cd", "fig4d", "fig4e"],
    "diffusion": ["fig5", "fig6b", "fig7", "fig2d"],
    "corners": ["fig8", "fig9"],
    "sensitivity": ["sensitivity"],
}
TARGETS = ["fig2d", "fig3b", "fig3cd", "fig4d", "fig4e", "fig5", "fig6b", "fig7", "fig8", "fig9"]

BASE = Path(workflow.basedir)
PKG = str(BASE / "src" / "replicate") + "/"
KERNEL_SRC = [PKG + m for m in ("dynamics.py", "geometry.py")]
SIM_SRC = KERNEL_SRC + [PKG + m for m in ("simio.py", "config.py")]
ANALYSIS_SRC = [PKG + m for m in ("analysis.py", "observables.py", "events.py", "geometry.py", "simio.py")]
MEASURE_SRC = [PKG + m for m in ("targets.py", "fits.py", "kinematics.py", "observables.py", "geometry.py", "dynamics.py", "simio.py", "config.py")]
PLOT_SRC = [PKG + m for m in ("plotting.py", "kinematics.py")] + [str(BASE / "workflow" / "scripts" / "matplotlibrc")]


def shards_of(experiment):
    spec = EXPERIMENTS[experiment]
    return [f"results/sim/{experiment}/shard{k}.npz" for k in range(spec["n_shards"])]


def target_experiments(target):
    return [e for e in TARGET_EXPERIMENTS[target] if e is not None]


def measure_inputs(wildcards):
    t = wildcards.target
    ins = {"analyses": [f"results/analysis/{e}.npz" for e in target_experiments(t)]}
    if t in ("fig6b", "fig7"):  # trajectories are drawn from the first shard's frames
        ins["frames"] = [shards_of(e)[0] for e in target_experiments(t)]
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
