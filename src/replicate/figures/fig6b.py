"""Fig. 6(b): a 10-minute trajectory of head, centre and tail in the R = 20 mm circle at Pe = 9.5
(Sec. diffusion in a circle)."""
from __future__ import annotations

import numpy as np

from .. import observables
from ..fits import across_shards, metric
from .context import MeasureContext, entry_schema

SECTION = "diffusion"
CAPTION = (
    "Fig. 6(b): 10-minute trajectory of head (blue), centre (red) and tail (green) in the R = 20 mm circle at Pe = 9.5."
)
ANALYSED = ("run",)
FRAMES = ("run",)
#: what each role's run must be (replicate.figures.role_errors, checked before any job)
ROLE_NEEDS = {
    "run": {"shape": ("circle",), "outlasts": "duration_s"}
}  # a trajectory in a circle, targets.fig6b.duration_s long


#: JSON schema of ``targets.fig6b``
CONFIG_SCHEMA = entry_schema(
    roles={"$ref": "#/definitions/run_role"},
    duration_s={"$ref": "#/definitions/pos"},
)


def runs(cfg: dict, add) -> dict:
    return dict(cfg["targets"]["fig6b"]["roles"])


def measure(ctx: MeasureContext, analyses, frames):
    a = analyses["run"]
    burn = ctx.analysis["burn_in_s"]
    head, centre, tail = observables.body_points(frames["run"], burn, ctx.target_config["duration_s"])
    metrics = {
        "contact_fraction": metric(
            across_shards(
                a["contact_fraction"], "", "fraction of samples with the head in contact (analysis.contact_rule)"
            ),
            "how much of the time the head follows the circular wall (paper: the rod moves along the boundary)",
        ),
        "mean_abs_psi_b": metric(
            across_shards(a["abs_psi_b_contact_mean"], "rad", "mean |psi_b| of head-in-contact samples"),
            "mean boundary angle at R = 20 mm, Pe = 9.5",
        ),
    }
    plot = {
        "head": head,
        "centre": centre,
        "tail": tail,
        "R": np.array(ctx.experiments[ctx.roles["run"]]["chamber"]["size_mm"]),
    }
    return metrics, plot

