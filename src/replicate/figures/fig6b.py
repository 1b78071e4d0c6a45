"""Fig. 6(b): a 10-minute trajectory of head, centre and tail in the R = 20 mm circle at Pe = 9.5
(Sec. diffusion in a circle)."""
from __future__ import annotations

import numpy as np

from .. import observables, plotting
from ..fits import across_shards, metric

SECTION = "diffusion"
CAPTION = "Fig. 6(b): 10-minute trajectory of head (blue), centre (red) and tail (green) in the R = 20 mm circle at Pe = 9.5."
ANALYSED = ("run",)
FRAMES = ("run",)


def runs(cfg: dict, add) -> dict:
    return dict(cfg["targets"]["fig6b"]["roles"])


def measure(p, A, F):
    a = A["run"]
    burn = p["analysis"]["burn_in_s"]
    head, centre, tail = observables.body_points(F["run"], burn, p["target_config"]["duration_s"])
    metrics = {
        "contact_fraction": metric(across_shards(a["contact_fraction"], "", "fraction of samples with the head in contact (analysis.contact_rule)"),
                                   "how much of the time the head follows the circular wall (paper: the rod moves along the boundary)"),
        "mean_abs_psi_b": metric(across_shards(a["abs_psi_b_contact_mean"], "rad", "mean |psi_b| of head-in-contact samples"),
                                 "mean boundary angle at R = 20 mm, Pe = 9.5"),
    }
    plot = {"head": head, "centre": centre, "tail": tail, "R": np.array(p["experiments"][p["roles"]["run"]]["chamber"]["size_mm"])}
    return metrics, plot


def draw(d, m):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(4, 4))
    plotting.trajectory(ax, d["head"], d["centre"], d["tail"])
    plotting.chamber_outline(ax, R=float(d["R"]))
    f = plotting.value(m, "contact_fraction")
    ax.set_title(f"Fig. 6(b) replica: 10 min, Pe = 9.5\nhead in contact {100 * f:.0f} % of the time" if f is not None else "Fig. 6(b)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7)  # beside the chamber: the trajectory fills it
    return fig
