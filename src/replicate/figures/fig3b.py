"""Fig. 3(b): boundary angle psi_b of the head in contact against the perimeter position s in the
40 mm square at Pe = 13, bounded by the kinematic curves of Eq. (5) (Sec. boundary alignment)."""
from __future__ import annotations

import numpy as np

from .. import geometry, kinematics, seeds
from ..fits import across_shards, exact, metric, per_shard
from .context import MeasureContext, entry_schema

SECTION = "kinematics"
CAPTION = (
    "Fig. 3(b): boundary angle psi_b of the head in contact vs perimeter position s in the {square_mm} mm square "
    "at Pe = {Pe}, with Eq. (5) from each corner (psi_b(0) = 0.01 rad) in both directions; corners dotted."
)
ANALYSED = ("run",)
FRAMES = ()
#: what each role's run must be (replicate.figures.role_errors, checked before any job)
ROLE_NEEDS = {"run": {"shape": ("square",)}}  # the fraction below the kinematic curve is of the square's walls


#: JSON schema of ``targets.fig3b``
CONFIG_SCHEMA = entry_schema(
    roles={"$ref": "#/definitions/run_role"},
)


def runs(cfg: dict, add) -> dict:
    return dict(cfg["targets"]["fig3b"]["roles"])


def measure(ctx: MeasureContext, analyses, frames):
    a = analyses["run"]
    l_r = ctx.model["l_r_mm"]
    side = float(a["side_mm"])
    k = len(a["n_frames"])
    bnd = a["contact_region"] != geometry.REGION_CORNER
    psi, s, sh = a["contact_psi_b"], a["contact_s"], a["contact_shard"]
    _, off = kinematics.envelope_offset(psi, s, side, l_r)
    inside = (off >= 0).astype(float)
    frac = per_shard(np.mean, sh[bnd], k, inside[bnd])
    rng = np.random.default_rng(seeds.analysis_seed("fig3b.scatter"))
    pick = rng.choice(len(psi), size=min(len(psi), 40000), replace=False) if len(psi) else np.zeros(0, int)
    s_curve = np.linspace(0, side, 400)
    metrics = {
        "fraction_below_kinematic_curve": metric(
            across_shards(
                frac,
                "",
                "fraction of boundary-region contact samples with |psi_b| "
                "<= Eq. (5) (psi_b(0)=0.01 rad) at their distance from the corner behind",
                float(inside[bnd].mean()) if bnd.any() else None,
            ),
            "share of boundary samples the Eq. (5) curves bound (paper: the curves bound the scatter)",
        ),
        "n_contact_samples": metric(exact(len(psi), "", "count"), "head-in-contact samples (incl. corners)"),
    }
    plot = {
        "s": s[pick],
        "psi_b": psi[pick],
        "region": a["contact_region"][pick],
        "side": np.array(side),
        "s_curve": s_curve,
        "psi_curve": kinematics.psi_b_of_s(s_curve, 0.01, l_r),
    }
    return metrics, plot

