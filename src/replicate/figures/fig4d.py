"""Fig. 4(d): psi_b(t) in the circle from Eq. (7), converging to psi_o = acos(l_r/2R), beside
the noise-free SPR kernel (Sec. kinematic model in a circle)."""
from __future__ import annotations

import numpy as np

from .. import dynamics, geometry, kernel_cache, kinematics, runspec, seeds
from ..base import multiple
from ..fits import exact, metric
from .context import MeasureContext, entry_schema

SECTION = "kinematics"
CAPTION = (
    "Fig. 4(d): psi_b(t) from Eq. (7) in the R = 20 mm circle for psi_b(0) = 0.01, 0.25, 0.5 psi_o, "
    "with the noise-free SPR kernel; converges to psi_o = acos(l_r/2R)."
)
ANALYSED = ()
FRAMES = ()
PAPER = ("K_psi_o",)
#: runs the noise-free kernel itself (the workflow orders it after the one compilation)
USES_KERNEL = True
#: frames of psi_b(t) drawn (the ODE's and the kernel's, every duration / FRAMES_DRAWN s)
FRAMES_DRAWN = 600


#: JSON schema of ``targets.fig4d``
CONFIG_SCHEMA = entry_schema(
    R_mm={"$ref": "#/definitions/pos"},
    psi0_over_psio={
        "type": "array",
        "items": {"type": "number", "exclusiveMinimum": 0, "exclusiveMaximum": 1},
        "minItems": 1,
    },
    duration_s={"$ref": "#/definitions/pos"},
)


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``targets.fig4d``: the circle is wide enough for a stable angle."""
    half = 0.5 * cfg["model"]["l_r_mm"]
    t = cfg["targets"]["fig4d"]
    msgs = []
    if not t["R_mm"] > half:
        msgs.append(f"config key targets.fig4d.R_mm: got {t['R_mm']!r}, allowed: a radius > l_r/2 = {half:g} mm "
                    "(Eq. (8) psi_o = acos(l_r/2R) needs l_r < 2R)")
    dt = cfg["model"]["dt_s"]
    if not multiple(t["duration_s"] / FRAMES_DRAWN, dt):  # the kernel records every duration / 600 s
        msgs.append(
            f"config key targets.fig4d.duration_s: got {t['duration_s']!r}, allowed: "
            f"{FRAMES_DRAWN} x a whole multiple of model.dt_s={dt} "
            f"(the noise-free run is recorded {FRAMES_DRAWN} times)"
        )
    return msgs


def runs(cfg: dict, add) -> dict:
    return {}


def measure(ctx: MeasureContext, analyses, frames):
    t_cfg = ctx.target_config
    R, l_r, v_r = t_cfg["R_mm"], ctx.model["l_r_mm"], ctx.model["v_r_mm_s"]
    psi_o = float(kinematics.stable_angle(R, l_r))
    T = t_cfg["duration_s"]
    t = np.linspace(0, T, FRAMES_DRAWN + 1)
    curves, sims, devs = [], [], []
    for frac in t_cfg["psi0_over_psio"]:
        psi0 = frac * psi_o
        curves.append(kinematics.psi_b_circle(t, psi0, v_r, l_r, R))
        th = -np.pi / 2 + psi0  # head at the bottom of the circle
        init = [-0.5 * l_r * np.cos(th), -R - 0.5 * l_r * np.sin(th), th, l_r]
        # the configured rod and its wall and body rules (replicate.runspec.model_params: the whole model:
        # section, issue 50), without noise
        m = dynamics.RodModel(**runspec.model_params(ctx.model, 1.0, v_r, False)).with_(D_r=0.0, D_t=0.0)
        rng = np.random.default_rng(seeds.analysis_seed("fig4d.kernel"))
        tr = kernel_cache.call(dynamics.simulate, geometry.circle(R), m, T, rng, record_interval=T / FRAMES_DRAWN,
                               initial=init)  # a damaged numba cache: emptied and compiled again (issue 51)
        n = tr.head / np.hypot(*tr.head.T)[:, None]
        tang = np.stack([-n[:, 1], n[:, 0]], -1)
        ps = np.arctan2((tr.axis * tang).sum(-1), (tr.axis * n).sum(-1))
        sims.append(ps)
        devs.append(np.abs(ps - curves[-1]).max())
    metrics = {
        "psi_o": metric(
            exact(psi_o, "rad", "Eq. (8) acos(l_r/2R)"), "stable boundary angle in the circle (paper: ~1.19 rad)"
        ),
        "psi_b_final_min": metric(
            exact(
                min(c[-1] for c in curves),
                "rad",
                f"Eq. (7) by solve_ivp at t = {T:g} s, smallest over initial conditions",
            ),
            "every solution converges to psi_o",
        ),
        "max_sim_vs_ode": metric(
            exact(max(devs), "rad", f"noise-free SPR kernel (dt = {ctx.model['dt_s']:g} s) vs Eq. (7)"),
            "kernel against the kinematic model",
        ),
    }
    plot = {
        "t": t,
        "curves": np.array(curves),
        "sims": np.array(sims),
        "fracs": np.array(t_cfg["psi0_over_psio"]),
        "psi_o": np.array(psi_o),
    }
    return metrics, plot

