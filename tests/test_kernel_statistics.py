"""The lane kernel keeps the statistics of the one-rod kernel it replaced, at reduced statistics.

Reference: the numbers the one-rod-per-call kernel of commit a44ed1d gave in its full workflow run
(`snakemake --cores 2 all_figures` on a fresh clone of that commit, config.yaml of that commit: the
same physics and analysis as now, 8 x 25000 s at Pe = 13, 4 x 5000 s in the circle, 4 x 20000 s at
Pe = 1 and 4 x 540000 s at Pe = 200), value and standard error as its metrics JSON reported them.
Each number is re-measured here with the lane kernel, the workflow's analysis and statistics code,
on a few percent of the simulated time, and must agree within N_SE combined standard errors.  The
same comparison must reject the rod at another Pe, so the test can fail.
"""
import math

import numpy as np
import pytest
import yaml
from tolerances import N_SE

from replicate import analysis, checker, config, dynamics, fits, geometry

#: metric -> (value, se) of the one-rod kernel at commit a44ed1d (results/metrics/*.json)
REFERENCE = {
    "mean_tau_Pe13": (9.52, 0.12),  # fig5
    "psi_c_mean_Dl0": (0.7921, 0.015),  # fig9
    "psi_c_sd_Dl0": (0.5696, 0.0030),
    "psi_c_mean_Dl3.6": (0.7984, 0.016),
    "psi_c_sd_Dl3.6": (0.5717, 0.0033),
    "mean_abs_psi_b_R20": (0.9548, 0.0085),  # fig4e, circle R = 20 mm, Pe = 9.5, v_r = 1.25 mm/s
    "corner_fraction_Pe1": (0.03202, 0.00082),  # fig7
    "corner_fraction_Pe200": (0.7753, 0.0035),
}

CFG = checker.load(yaml.safe_load(open(config.ROOT / "config.yaml")))
AN = CFG["analysis"]
SQ = {"shape": "square", "size_mm": 40.0}


def _run(chamber, Pe, lanes, duration, D_l=0.0, v_r=1.74, seed=0):
    m = CFG["model"]
    model = dynamics.RodModel.from_peclet(
        Pe,
        v_r=v_r,
        dt=m["dt_s"],
        D_l=D_l,
        l_min=m["length"]["l_min_mm"] if D_l else None,
        l_max=m["length"]["l_max_mm"] if D_l else None,
    )
    run = dynamics.simulate_lanes(
        geometry.from_spec(chamber), model, duration, np.random.default_rng(seed), lanes, record_interval=1.0
    )
    f = run.frames
    shard = {
        "t": run.t,
        "centre": f[:, :, :2],
        "theta": f[:, :, 2],
        "length": f[:, :, 3],
        "contact_steps": f[:, :, 4].astype(np.int64),
    }
    return analysis.analyse_experiment({"chamber": chamber}, [shard], AN)


def _measure(Pe13=13.0):
    out = {}
    for tag, D_l in (("Dl0", 0.0), ("Dl3.6", CFG["model"]["length"]["D_l_mm2_s"])):
        a = _run(SQ, Pe13, 16, 3200.0, D_l=D_l, seed=1 if D_l else 0)
        tau = a["stay_tau"]
        if tag == "Dl0":
            out["mean_tau_Pe13"] = (tau.mean(), tau.std(ddof=1) / math.sqrt(len(tau)))
        pu = fits.units.psic_units(a)
        for stat in ("mean", "sd"):
            e = fits.cluster_bootstrap(a["psic_value"], pu.of[a["psic_stay"]], stat, "rad", "", seed=7, kind=pu.kind,
                                       k=pu.k)
            out[f"psi_c_{stat}_{tag}"] = (e.value, e.se)
    # 16 rods (an interval needs 16 independent units: replicate.fits.units), 600 s each after the burn-in:
    # the 9600 analysed rod-s of the 8 x 1200 s this test ran before
    a = _run({"shape": "circle", "size_mm": 20.0}, 9.5, 16, 800.0, v_r=1.25, seed=2)
    e = fits.across_shards(a["abs_psi_b_contact_mean"], "rad", "")
    out["mean_abs_psi_b_R20"] = (e.value, e.se)
    for Pe in (1.0, 200.0):
        a = _run(SQ, Pe, 16, 2200.0, seed=3)
        rc = a["region_counts"]
        e = fits.across_shards(rc[:, 2] / rc.sum(1), "", "")
        out[f"corner_fraction_Pe{Pe:g}"] = (e.value, e.se)
    return out


def _z(key, got):
    (v0, s0), (v1, s1) = REFERENCE[key], got[key]
    return (v1 - v0) / math.hypot(s0, s1)


@pytest.fixture(scope="module")
def measured():
    return _measure()


@pytest.mark.parametrize("key", list(REFERENCE))
def test_lane_kernel_agrees_with_the_one_rod_kernel(measured, key):
    z = _z(key, measured)
    assert abs(z) <= N_SE, (
        f"{key}: lane kernel {measured[key][0]:.4g} +- {measured[key][1]:.2g}, one-rod kernel {REFERENCE[key]}, z = "
        f"{z:+.2f}"
    )


def test_the_comparison_rejects_another_peclet_number():
    """<tau> of the rod at Pe = 20 (14.6 s in the full runs) is far outside 3 se of the Pe = 13 reference."""
    a = _run(SQ, 20.0, 16, 3200.0)
    tau = a["stay_tau"]
    z = _z("mean_tau_Pe13", {"mean_tau_Pe13": (tau.mean(), tau.std(ddof=1) / math.sqrt(len(tau)))})
    assert abs(z) > N_SE
