"""Fig. 7: 10-minute trajectories in the 40 mm square at high Pe, Pe = 13 and Pe = 1 -- the three
regimes of corner trapping (Sec. IV B)."""
from __future__ import annotations

import numpy as np

from .. import fits, geometry, observables
from ..fits import across_shards, metric
from . import fig5
from .context import MeasureContext, entry_schema

SECTION = "diffusion"
CAPTION = (
    "Fig. 7: 10-minute trajectories in the square at high Pe, Pe = 13 and Pe = 1 (the three regimes), "
    "each panel with its time share in corners and the corners its head enters.  "
    "The paper's (a) is a rod 'trapped indefinitely' in one corner; "
    "metric corners_visited says whether the drawn trajectory is, "
    "and one_stay_share (from the long runs) the chance that any 10-minute trajectory at that Pe is: "
    "the regime begins where that chance is large, beyond this panel's Pe where it is small."
)
ANALYSED = ("sweep",)
FRAMES = ("trajectories",)
#: what each role's run must be (replicate.figures.role_errors, checked before any job)
ROLE_NEEDS = {"sweep": {"shape": ("square",)}, "trajectories": {"shape": ("square",)}}  # drawn in the square


#: JSON schema of ``targets.fig7``
CONFIG_SCHEMA = entry_schema(
    Pe={"$ref": "#/definitions/pos_list"},
    duration_s={"$ref": "#/definitions/pos"},
    record_interval_s={"$ref": "#/definitions/pos"},
)


def runs(cfg: dict, add) -> dict:
    """Trajectories from short runs recorded every ``targets.fig7.record_interval_s`` (0.1 s); the numbers
    from fig5's long runs at these Pe."""
    t7 = cfg["targets"]["fig7"]
    sq = cfg["chambers"][cfg["targets"]["fig5"]["chamber"]]
    traj = [add(f"traj_pe{pe:g}", chamber=sq, Pe=pe, length_fluctuations=False, n_shards=1,
                duration_s=t7["duration_s"] + cfg["analysis"]["burn_in_s"], record_interval_s=t7["record_interval_s"])
            for pe in t7["Pe"]]
    return {"trajectories": traj, "sweep": fig5.sweep(cfg, add, t7["Pe"])}


def _visited(head: np.ndarray, side: float, d_c: float):
    """How many of the square's four corners the head comes within d_c of (one trajectory: no error)."""
    v = np.array([(0.0, 0.0), (side, 0.0), (side, side), (0.0, side)])
    d = np.linalg.norm(head[:, None, :] - v[None, :, :], axis=-1) if len(head) else np.zeros((0, 4))
    n = int((d < d_c).any(axis=0).sum())
    return fits.exact(n, "", f"corners within d_c = {d_c:g} mm of the head at some frame (one trajectory)")


def measure(ctx: MeasureContext, analyses, frames):
    burn = ctx.analysis["burn_in_s"]
    plot, metrics = {"head": {}, "centre": {}, "tail": {}}, {}  # read by replicate.drawings.fig7.Plot
    pes = []
    for i, (name, a) in enumerate(zip(ctx.roles["sweep"], analyses["sweep"])):
        pe = ctx.experiments[name]["Pe"]
        pes.append(pe)
        head, centre, tail = observables.body_points(frames["trajectories"][i], burn, ctx.target_config["duration_s"])
        plot["head"][str(i)], plot["centre"][str(i)], plot["tail"][str(i)] = head, centre, tail
        rc = a["region_counts"]
        frac = rc[:, geometry.REGION_CORNER] / rc.sum(1)
        metrics[f"corner_fraction_Pe{pe:g}"] = metric(
            across_shards(frac, "", "fraction of samples with the head in a corner region"),
            f"time share trapped in corners at Pe = {pe:g}",
        )
        metrics[f"corners_visited_Pe{pe:g}"] = metric(
            _visited(head, float(analyses["sweep"][0]["side_mm"]), ctx.analysis["d_c_mm"]),
            f"corners the drawn {ctx.target_config['duration_s']:g}-s trajectory's head enters at Pe = {pe:g} "
            "(the paper's Fig. 7(a): trapped in one corner for good at high Pe)",
        )
        span = np.asarray(a["n_frames"], float) * ctx.analysis["sample_interval_s"]  # each rod's analysed time
        metrics[f"one_stay_share_Pe{pe:g}"] = metric(
            fits.window_in_one_stay(a, span, ctx.target_config["duration_s"]),
            f"chance that a {ctx.target_config['duration_s']:g}-s trajectory started at a random time stays "
            f"in one corner throughout (one stay) at Pe = {pe:g}: the paper's 'trapped indefinitely' (Fig. 7(a))",
        )
        metrics[f"mean_tau_Pe{pe:g}"] = metric(
            fits.stay_mean(fits.stays_of(a), unit="s", n_resamples=ctx.analysis["stay_resamples"]),
            f"<tau> at Pe = {pe:g}",
        )
    plot["Pe"] = np.array(pes)
    # trajectories: the short runs, numbers: the long runs
    plot["side"] = float(analyses["sweep"][0]["side_mm"])
    return metrics, plot

