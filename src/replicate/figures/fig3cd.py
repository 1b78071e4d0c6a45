"""Fig. 3(c,d): head and centre velocity along the wall against sin psi_b, Eq. (1) and
Eq. (6) (Sec. boundary alignment, kinematic model)."""
from __future__ import annotations

import numpy as np

from .. import fits, seeds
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
FRAMES = ()
#: what each role's run must be (replicate.figures.role_errors, checked before any job)
ROLE_NEEDS = {"run": {"shape": ("square",), "length_fluctuations": False}}  # flat walls, a rigid rod (Eq. (1))
PAPER = ("K_vh_fit", "K_vc_sin3", "E_vh")


#: JSON schema of ``targets.fig3cd`` (defaults filled in)
CONFIG_SCHEMA = entry_schema(
    roles={"$ref": "#/definitions/run_role", "default": {"run": "square_pe13"}},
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


def runs(cfg: dict, add) -> dict:
    return dict(cfg["targets"]["fig3cd"]["roles"])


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
            "head speed from the fit of Eq. (1); the model's v_r = %.2f mm/s" % v_r,
        ),
        "v_c_fit": metric(
            across_shards(
                per_shard(slope, sh, k, x**3, vc),
                "mm/s",
                "least squares v_c_par = a sin^3 psi_b through the origin (Eq. (6))",
                vc_fit.value,
            ),
            "prefactor a of v_c_par = a sin^3 psi_b; Eq. (6) says a = v_r",
        ),
        "v_h_linear_slope": metric(
            lin["slope"],
            "slope of an unconstrained straight line v_h_par vs sin psi_b (samples correlated: se optimistic)",
        ),
        "v_h_linear_intercept": metric(lin["intercept"], "intercept of that line (mm/s)"),
    }
    metrics["v_c_residual_mid"] = _mid_residual(bins, mc, ec, vc_fit.value, cnt)
    rng = np.random.default_rng(seeds.analysis_seed("fig3cd.scatter"))
    pick = rng.choice(len(x), size=min(len(x), 20000), replace=False) if len(x) else np.zeros(0, int)
    plot = {
        "x": x[pick],
        "vh": vh[pick],
        "vc": vc[pick],
        "bin_centre": 0.5 * (bins[1:] + bins[:-1]),
        "vh_mean": mh,
        "vh_se": eh,
        "vc_mean": mc,
        "vc_se": ec,
        "v_r": np.array(v_r),
        "vh_fit": np.array(vh_fit.value),
        "vc_fit": np.array(vc_fit.value),
    }
    return metrics, plot

