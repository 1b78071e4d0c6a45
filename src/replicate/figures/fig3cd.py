"""Fig. 3(c,d): head and centre velocity along the wall against sin psi_b, Eq. (1) and
Eq. (6) (Sec. boundary alignment, kinematic model)."""
from __future__ import annotations

import math

import numpy as np

from .. import analysis, fits, geometry, seeds
from ..fits import across_shards, metric, per_shard
from .context import MeasureContext, entry_schema

SECTION = "kinematics"
CAPTION = (
    "Fig. 3(c,d): head and centre velocity along the wall vs sin psi_b, binned means, fits, "
    "and the paper's Eq. (1) and Eq. (6) with the run's v_r; a model analogue of the paper's experimental panels.  "
    "In (d) the one-parameter fit of Eq. (6) is set by the samples at |sin psi_b| near 1; "
    "metric v_c_residual_mid gives the largest gap of the binned means from the fitted curve at 0.2 <= |sin psi_b| "
    "<= 0.8, in standard errors of that bin."
)
ANALYSED = ("run",)
#: a short run of the same physics recorded at every step: the sliding law measured at the dynamics' own
#: resolution (issue 48), beside the fits at the analysis' sampling interval (a check of the sampling)
FRAMES = ("steps",)
FRAMES_ALL_RODS = True
#: what each role's run must be (replicate.figures.role_errors, checked before any job)
ROLE_NEEDS = {"run": {"shape": ("square",), "length_fluctuations": False}}  # flat walls, a rigid rod (Eq. (1))
#: rods of the every-step run: an interval needs 16 independent units (replicate.fits.units)
STEP_LANES = 16
PAPER = ("K_vh_fit", "K_vc_sin3", "K_vh_step", "K_vc_step", "E_vh")


#: JSON schema of ``targets.fig3cd``
CONFIG_SCHEMA = entry_schema(
    roles={"$ref": "#/definitions/run_role"},
    step_run_s={"$ref": "#/definitions/pos"},
    step_run_steps={"type": "integer", "minimum": 2},
)


def _mid_residual(bins, mean, se, a: float, cnt) -> dict:
    """The largest gap of the binned mean v_c_par from the fitted a sin^3 psi_b over the bins with
    0.2 <= |sin psi_b| <= 0.8 (mm/s), with that bin's se (samples correlated within a contact: the
    se is optimistic) and its distance in se."""
    c = 0.5 * (bins[1:] + bins[:-1])
    ok = (np.abs(c) >= 0.2) & (np.abs(c) <= 0.8) & np.isfinite(mean) & np.isfinite(se) & (se > 0)
    if not ok.any():
        return metric(fits.Estimate(np.nan, np.nan, np.nan, np.nan, 0, "mm/s", "no bin"), "mid-angle residual")
    r = mean - a * c**3
    i = np.flatnonzero(ok)[np.argmax(np.abs(r[ok]))]
    est = fits.Estimate(float(r[i]), float(se[i]), float(r[i] - 1.96 * se[i]), float(r[i] + 1.96 * se[i]),
                        int(cnt[i]), "mm/s", f"binned mean minus a sin^3 psi_b at sin psi_b = {c[i]:.2f}; "
                        f"{abs(r[i]) / se[i]:.1f} se from the fitted curve (se optimistic: correlated samples)",
                        "samples")
    return metric(est, "largest gap of the binned v_c_par from the fitted Eq. (6) at 0.2 <= |sin psi_b| <= 0.8")


#: most frames per rod of the every-step run (16 rods x 1e6 frames x 5 numbers: 0.6 GB, under the 4 GiB shard
#: limit); a finer step records a shorter run (fewer seconds, as many frames)
STEP_MAX_FRAMES = 1_000_000


def _step_run_s(cfg: dict) -> tuple[float, float]:
    """(analysed s per rod, whole run s) of the every-step run: ``step_run_s`` or ``step_run_steps``
    steps, the longer, burn-in included at most :data:`STEP_MAX_FRAMES` steps."""
    t, dt, burn = cfg["targets"]["fig3cd"], cfg["model"]["dt_s"], cfg["analysis"]["burn_in_s"]
    frames = min(math.ceil((burn + max(t["step_run_s"], t["step_run_steps"] * dt)) / dt - 1e-9), STEP_MAX_FRAMES)
    whole = frames * dt  # whole steps (a coarse step such as 0.862 s does not tile 1700 s)
    return whole - burn, whole


def config_errors(cfg: dict) -> list[str]:
    """The every-step run must hold ``step_run_steps`` steps after the burn-in in STEP_MAX_FRAMES frames."""
    dt, burn = cfg["model"]["dt_s"], cfg["analysis"]["burn_in_s"]
    steps = cfg["targets"]["fig3cd"]["step_run_steps"]
    if (burn + steps * dt) / dt > STEP_MAX_FRAMES:
        return [f"config key model.dt_s: got {dt!r} s, allowed: a step at which fig3cd's run recorded at every step "
                f"holds the burn-in (analysis.burn_in_s = {burn:g} s) and targets.fig3cd.step_run_steps = {steps} "
                f"steps in {STEP_MAX_FRAMES} frames per rod: dt >= {burn / (STEP_MAX_FRAMES - steps):.3g} s"]
    return []


def runs(cfg: dict, add) -> dict:
    """The ``run`` role's run (the paper's sampled velocities), and ``steps``: the same chamber, Pe and
    model recorded at every step dt, each of :data:`STEP_LANES` rods for the longer of
    ``step_run_s`` and ``step_run_steps`` steps after the burn-in."""
    roles = dict(cfg["targets"]["fig3cd"]["roles"])
    e = cfg["experiments"][roles["run"]]
    roles["steps"] = add("wall_steps", alone=True, chamber=cfg["chambers"][e["chamber"]], Pe=e["Pe"],
                         length_fluctuations=False, n_shards=1, lanes=STEP_LANES, v_r=e.get("v_r_mm_s"),
                         duration_s=_step_run_s(cfg)[1], record_interval_s=cfg["model"]["dt_s"])
    return roles


def step_kinematics(ctx: MeasureContext, rods: list[dict]) -> dict:
    """v_h_par = a sin psi_b (Eq. (1)) and v_c_par = a sin^3 psi_b (Eq. (6)) from velocities between
    consecutive simulation steps of the ``steps`` run (its every rod), the same observables as the
    sampled fits (replicate.analysis.analyse_shard at a sampling interval of one step): the sliding law
    as the dynamics realise it, whatever the analysis' sampling interval.  Per-rod slopes, their mean
    over the rods (t interval)."""
    spec = ctx.experiments[ctx.roles["steps"]]
    step = float(spec["record_interval_s"])
    chamber = geometry.from_spec(spec["chamber"])
    params = dict(ctx.analysis, sample_interval_s=step)
    xs, vhs, vcs, shs = [], [], [], []
    for i, rod in enumerate(rods):
        a = analysis.analyse_shard(chamber, analysis.sample(rod, ctx.analysis["burn_in_s"], step), params)
        xs.append(a["pair_sin_psi_b"])
        vhs.append(a["pair_v_h"])
        vcs.append(a["pair_v_c"])
        shs.append(np.full(len(a["pair_v_h"]), i))
    x, vh, vc, sh = (np.concatenate(v) if v else np.zeros(0) for v in (xs, vhs, vcs, shs))
    k = len(rods)
    slope = lambda xx, yy: fits.linear_through_origin(xx, yy, "mm/s").value  # noqa: E731
    what = f"velocities between consecutive steps (dt = {step:g} s) of {k} rods"
    return {
        "v_h_fit_step": metric(
            across_shards(per_shard(slope, sh, k, x, vh), "mm/s",
                          f"least squares v_h_par = v_h sin psi_b through the origin (Eq. (1)), {what}",
                          fits.linear_through_origin(x, vh, "mm/s").value),
            "head speed from the fit of Eq. (1) at the step's own resolution (the sliding law as the dynamics "
            "realise it); against v_h_fit, the same at the analysis' sampling interval",
        ),
        "v_c_fit_step": metric(
            across_shards(per_shard(slope, sh, k, x**3, vc), "mm/s",
                          f"least squares v_c_par = a sin^3 psi_b through the origin (Eq. (6)), {what}",
                          fits.linear_through_origin(x**3, vc, "mm/s").value),
            "prefactor a of v_c_par = a sin^3 psi_b at the step's own resolution; Eq. (6) says a = v_r",
        ),
    }


def measure(ctx: MeasureContext, analyses, frames):
    a = analyses["run"]
    v_r = ctx.experiments[ctx.roles["run"]]["model"]["v_r"]
    x, vh, vc, sh = a["pair_sin_psi_b"], a["pair_v_h"], a["pair_v_c"], a["pair_shard"]
    k = len(a["n_frames"])
    slope = lambda xx, yy: fits.linear_through_origin(xx, yy, "mm/s").value  # noqa: E731
    vh_fit = fits.linear_through_origin(x, vh, "mm/s")
    vc_fit = fits.linear_through_origin(x**3, vc, "mm/s")
    lin = fits.linear_fit(x, vh, "mm/s")
    bins = np.linspace(-1, 1, 21)
    idx = np.clip(np.digitize(x, bins) - 1, 0, 19)
    cnt = np.bincount(idx, minlength=20)

    def binned(y):
        m = np.bincount(idx, y, 20) / np.maximum(cnt, 1)
        sd = np.sqrt(np.maximum(np.bincount(idx, y * y, 20) / np.maximum(cnt, 1) - m**2, 0))
        return np.where(cnt > 1, m, np.nan), np.where(cnt > 1, sd / np.sqrt(np.maximum(cnt, 1)), np.nan)

    mh, eh = binned(vh)
    mc, ec = binned(vc)
    metrics = {
        "v_h_fit": metric(
            across_shards(
                per_shard(slope, sh, k, x, vh),
                "mm/s",
                "least squares v_h_par = v_h sin psi_b through the origin (Eq. (1))",
                vh_fit.value,
            ),
            "head speed from the fit of Eq. (1) over the analysis' sampling interval (a check of the sampling, "
            "not of the sliding law: v_h_fit_step is that); the model's v_r = %.2f mm/s" % v_r,
        ),
        "v_c_fit": metric(
            across_shards(
                per_shard(slope, sh, k, x**3, vc),
                "mm/s",
                "least squares v_c_par = a sin^3 psi_b through the origin (Eq. (6))",
                vc_fit.value,
            ),
            "prefactor a of v_c_par = a sin^3 psi_b over the analysis' sampling interval (a check of the "
            "sampling); Eq. (6) says a = v_r",
        ),
        "v_h_linear_slope": metric(
            lin["slope"],
            "slope of an unconstrained straight line v_h_par vs sin psi_b (samples correlated: se optimistic)",
        ),
        "v_h_linear_intercept": metric(lin["intercept"], "intercept of that line (mm/s)"),
    }
    metrics["v_c_residual_mid"] = _mid_residual(bins, mc, ec, vc_fit.value, cnt)
    metrics.update(step_kinematics(ctx, frames["steps"]))
    rng = np.random.default_rng(seeds.analysis_seed("fig3cd.scatter"))
    pick = rng.choice(len(x), size=min(len(x), 20000), replace=False) if len(x) else np.zeros(0, int)
    plot = {
        "x": x[pick],
        "samples": {"vh": vh[pick], "vc": vc[pick]},
        "bin_centre": 0.5 * (bins[1:] + bins[:-1]),
        "mean": {"vh": mh, "vc": mc},
        "se": {"vh": eh, "vc": ec},
        "fit": {"vh": vh_fit.value, "vc": vc_fit.value},
        "v_r": v_r,
    }  # read by replicate.drawings.fig3cd.Plot
    return metrics, plot

