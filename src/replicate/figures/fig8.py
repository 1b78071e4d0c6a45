"""Fig. 8(b,c): probability map of |psi_b| against mod(s, l) without and with length fluctuations,
with the kinematic curve of Eq. (5) (Sec. length fluctuations)."""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from .. import fits, geometry, kinematics
from ..fits import across_shards, metric, per_shard
from .context import DL_ROLES, MeasureContext, entry_schema

SECTION = "corners"
CAPTION = (
    "Fig. 8(b,c): probability map of abs(psi_b) vs mod(s, l) without and with length fluctuations (D_l = 3.6 mm^2/s), "
    "with Eq. (5)."
)
ANALYSED = ("rigid", "fluct")
FRAMES = ()
#: what each role's run must be (replicate.figures.role_errors, checked before any job)
ROLE_NEEDS = {"rigid": {"shape": ("square",), "length_fluctuations": False},
              "fluct": {"shape": ("square",), "length_fluctuations": True}}
PAPER = ("S_lenfluc_angle",)
#: metric suffix of each role (the names the paper's claims refer to)
TAGS = {"rigid": "Dl0", "fluct": "Dl3.6"}


#: JSON schema of ``targets.fig8``
CONFIG_SCHEMA = entry_schema(
    roles=DL_ROLES,
)


def runs(cfg: dict, add) -> dict:
    return dict(cfg["targets"]["fig8"]["roles"])


def psi_edges(width: float) -> np.ndarray:
    """Edges of the |psi_b| bins: [0, pi] cut into 2 round(pi/2 / width) equal bins (pi/2 an edge), so that
    every contact sample falls in a bin.  The paper's map spans [0, pi/2], but a head within the contact
    distance can point away from the wall (|psi_b| > pi/2: 3 % of the samples at D_l = 0, 5 % at
    D_l = 3.6 in the default build, metric share_away_from_wall_*), and bins that stopped at pi/2 left
    them out; bins that stopped at the last 0.1-rad multiple, 1.5, left out 7-11 % more."""
    n = max(1, int(round(0.5 * np.pi / width)))  # bins per half: pi/2, the paper's axis end, is an edge
    return np.linspace(0.0, np.pi, 2 * n + 1)


def measure(ctx: MeasureContext, analyses, frames):
    l_r = ctx.model["l_r_mm"]
    metrics, plot = {}, {"H": {}}  # read by replicate.drawings.fig8.Plot
    bins_s = None
    means = {}
    for role, tag in TAGS.items():
        a = analyses[role]
        side = float(a["side_mm"])
        k = len(a["n_frames"])
        psi, s, sh = a["contact_psi_b"], a["contact_s"], a["contact_shard"]
        sp, off = kinematics.envelope_offset(psi, s, side, l_r)
        bnd = a["contact_region"] != geometry.REGION_CORNER
        bins_s = np.linspace(0, side, 41)
        bins_p = psi_edges(ctx.analysis["psi_bin_rad"])
        H, _, _ = np.histogram2d(np.mod(s, side), np.abs(psi), bins=[bins_s, bins_p], density=True)
        plot["H"][tag] = H
        plot["bins_p"] = bins_p
        inside = (off >= 0).astype(float)
        metrics[f"fraction_below_curve_{tag}"] = metric(
            across_shards(
                per_shard(np.mean, sh[bnd], k, inside[bnd]),
                "",
                "fraction of boundary-region samples with |psi_b| <= Eq. (5)",
                float(inside[bnd].mean()),
            ),
            f"share of boundary samples bounded by the kinematic curve ({tag})",
        )
        away = (np.abs(psi) > 0.5 * np.pi).astype(float)
        metrics[f"share_away_from_wall_{tag}"] = metric(
            across_shards(per_shard(np.mean, sh, k, away), "", "fraction of contact samples with |psi_b| > pi/2",
                          float(away.mean()) if away.size else None),
            f"share of the map's samples whose head, in contact, points away from the wall (|psi_b| > pi/2, "
            f"above the paper's axis) ({tag})",
        )
        ab = np.abs(psi[bnd])
        means[tag] = per_shard(np.mean, sh[bnd], k, ab)
        means[tag] = across_shards(means[tag], "rad", "mean |psi_b| of boundary-region samples", float(ab.mean()))
        metrics[f"mean_abs_psi_b_boundary_{tag}"] = metric(means[tag], f"mean boundary angle ({tag})")
    a, b = means["Dl3.6"], means["Dl0"]
    se = math.hypot(a.se, b.se)
    d = fits.wald(
        a.value - b.value,
        se,
        min(a.n, b.n),
        "rad",
        "mean |psi_b| (D_l = 3.6) - (D_l = 0); independent runs: se = hypot of the two se",
    )
    d = dataclasses.replace(d, n_of=f"independent values (the fewer of the two runs' {min(a.units, b.units)} rods)",
                            units=min(a.units, b.units))
    metrics["delta_mean_abs_psi_b"] = metric(
        d,
        "effect of length fluctuations on boundary alignment "
        "(paper: fluctuations increase the body-wall angle, i.e. lower psi_b)",
    )
    plot["bins_s"] = bins_s
    sc = np.linspace(0, bins_s[-1], 300)
    plot["s_curve"], plot["psi_curve"] = sc, kinematics.psi_b_of_s(sc, 0.01, l_r)
    return metrics, plot

