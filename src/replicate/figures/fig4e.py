"""Fig. 4(e): the stable angle psi_o against R/l_r (Eq. (8)) with the simulated mean
|psi_b| in circles of several radii at Pe = 9.5 (Sec. kinematic model in a circle)."""
from __future__ import annotations

import numpy as np

from .. import kinematics
from ..fits import across_shards, metric, per_shard
from .context import MeasureContext, entry_schema

SECTION = "kinematics"
CAPTION = (
    "Fig. 4(e): stable angle psi_o vs R/l_r (Eq. (8)) with the simulated mean abs(psi_b) at Pe = 9.5 (v_r = 1.25 mm/s) "
    "and the paper's simulation (0.6 +- 0.3 rad) and experiment (0.8 +- 0.2 rad)."
)
ANALYSED = ("radii",)
FRAMES = ()
PAPER = ("S_circle_mean_psi_b", "E_circle_psi_b")


#: JSON schema of ``targets.fig4e``
CONFIG_SCHEMA = entry_schema(
    R_mm={"$ref": "#/definitions/pos_list"},
    Pe={"$ref": "#/definitions/pos"},
    v_r_mm_s={"$ref": "#/definitions/pos"},
    n_shards={"$ref": "#/definitions/posint"},
    lanes={"type": "integer", "minimum": 1, "maximum": 4096},
    shard_duration_s={"$ref": "#/definitions/pos"},
    record_interval_s={"$ref": "#/definitions/pos"},
)


def runs(cfg: dict, add) -> dict:
    """One circle per radius of targets.fig4e.R_mm (a radius equal to an existing run's reuses it)."""
    f4 = cfg["targets"]["fig4e"]
    return {
        "radii": [
            add(
                f"circle_r{R:g}",
                chamber={"shape": "circle", "size_mm": R},
                Pe=f4["Pe"],
                v_r=f4["v_r_mm_s"],
                length_fluctuations=False,
                n_shards=f4["n_shards"],
                duration_s=f4["shard_duration_s"],
                record_interval_s=f4["record_interval_s"],
                lanes=f4["lanes"],
            )
            for R in f4["R_mm"]
        ]
    }


def measure(ctx: MeasureContext, analyses, frames):
    l_r = ctx.model["l_r_mm"]
    Rs, means, lo, hi, sds = [], [], [], [], []
    metrics = {}
    for name, a in zip(ctx.roles["radii"], analyses["radii"]):
        R = float(ctx.experiments[name]["chamber"]["size_mm"])
        k = len(a["n_frames"])
        ab = np.abs(a["contact_psi_b"])
        est = across_shards(
            a["abs_psi_b_contact_mean"],
            "rad",
            "mean |psi_b| of head-in-contact samples",
            float(ab.mean()) if len(ab) else None,
        )
        sd = across_shards(
            per_shard(np.std, a["contact_shard"], k, ab),
            "rad",
            "sd of |psi_b| of head-in-contact samples",
            float(ab.std()) if len(ab) else None,
        )
        Rs.append(R / l_r)
        means.append(est.value)
        lo.append(est.ci_low)
        hi.append(est.ci_high)
        sds.append(sd.value)
        metrics[f"mean_abs_psi_b_R{R:g}"] = metric(est, f"simulated mean |psi_b| at R/l_r = {R / l_r:.3g}")
        metrics[f"sd_abs_psi_b_R{R:g}"] = metric(sd, f"spread (sd) of |psi_b| at R/l_r = {R / l_r:.3g}")
    ratio = np.linspace(0.5, 5, 300)
    plot = {
        "ratio": np.array(Rs),
        "mean": np.array(means),
        "ci_low": np.array(lo),
        "ci_high": np.array(hi),
        "sd": np.array(sds),
        "curve_ratio": ratio,
        "curve_psi_o": kinematics.stable_angle(ratio * l_r, l_r),
    }
    return metrics, plot

