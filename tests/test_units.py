"""The one rule for every interval (replicate.fits.units, issue 48): independent units, at least 16 of
them; the correlation time it sets blocks by; the refusals; and every metrics file of this checkout's
build read for an interval on fewer units."""
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import build_in_checkout

from replicate import fits
from replicate.fits import units

ROOT = Path(__file__).resolve().parents[1]


def _ar1(rng, phi: float, n: int) -> np.ndarray:
    x = np.empty(n)
    x[0] = rng.normal() / math.sqrt(1 - phi**2)
    e = rng.normal(size=n)
    for i in range(1, n):
        x[i] = phi * x[i - 1] + e[i]
    return x


@pytest.mark.parametrize("phi", [0.0, 0.5, 0.8])
def test_the_integrated_time_of_an_ar1_process(phi):
    """tau_int = (1 + phi) / (1 - phi) for x_i = phi x_{i-1} + noise: 1, 3 and 9 steps."""
    rng = np.random.default_rng(48)
    got = units.integrated_time([_ar1(rng, phi, 20000) for _ in range(4)])
    want = (1 + phi) / (1 - phi)
    assert got == pytest.approx(want, rel=0.15), (phi, got, want)


def test_blocks_are_at_least_five_correlation_times_and_rods_win_at_16():
    rng = np.random.default_rng(1)

    def run(R, T, rate=0.05):
        tau, t0, rod = [], [], []
        for r in range(R):
            t = np.cumsum(rng.exponential(1 / rate, int(T * rate * 1.5)))
            t = t[t < T]
            t0.append(t)
            tau.append(rng.exponential(10.0, t.size))
            rod.append(np.full(t.size, r))
        return {"stay_tau": np.concatenate(tau), "stay_t0": np.concatenate(t0), "stay_shard": np.concatenate(rod),
                "cens_tau": np.zeros(0), "cens_shard": np.zeros(0, int),
                "rod_t_first": np.zeros(R), "rod_t_last": np.full(R, float(T))}

    a = run(16, 1000.0)
    u = units.stay_units(a)
    assert u.kind == "rods" and u.k == 16 and np.array_equal(u.of, a["stay_shard"])
    a = run(2, 20000.0)
    u = units.stay_units(a)
    per_stay = 2 * 20000.0 / len(a["stay_tau"])
    assert u.kind == "blocks" and u.block_s >= units.BLOCK_TIMES * u.tau_int * per_stay - 1e-9
    assert u.k == 2 * math.floor(20000.0 / u.block_s) and u.k >= 16
    widths = [np.ptp(a["stay_t0"][u.of == b]) for b in range(u.k)]
    assert max(widths) < 2 * u.block_s  # each block one stretch of one rod, shorter than 2 L
    assert set(np.unique(u.of[a["stay_shard"] == 0])).isdisjoint(np.unique(u.of[a["stay_shard"] == 1]))
    # the blocked interval of <tau> from 2 rods: the width the stays' own scatter gives (i.i.d. here),
    # not the range of 2 rod means (what the study's 2-rod bootstrap printed before)
    est = fits.stay_mean(fits.stays_of(a), n_resamples=1000)
    wald = 2 * 1.96 * a["stay_tau"].std(ddof=1) / math.sqrt(len(a["stay_tau"]))
    assert est.units == u.k and abs((est.ci_high - est.ci_low) / wald - 1) < 0.3
    two = fits.stay_mean(a["stay_tau"], a["stay_shard"])
    assert two.units == 2 and math.isnan(two.ci_low) and "no interval for <tau>: 2 independent rods" in two.method


def test_fewer_than_16_units_give_no_interval_and_require_refuses():
    rng = np.random.default_rng(2)
    v = rng.normal(size=150)
    e = fits.across_shards(v[:15], "rad", "mean |psi_b|")
    assert math.isnan(e.se) and math.isnan(e.ci_low) and e.units == 15 and "no interval for mean |psi_b|" in e.method
    assert not math.isnan(fits.across_shards(v[:16], "rad", "x").ci_low)
    c = fits.cluster_bootstrap(v, np.arange(150) % 10, "mean", "rad", "mean psi_c", seed=1)
    assert c.units == 10 and math.isnan(c.ci_low) and "no interval for mean psi_c" in c.method
    c = fits.cluster_bootstrap(v, np.arange(150) % 10, "mean", "rad", "mean psi_c", seed=1, k=20)
    assert c.units == 20 and not math.isnan(c.ci_low)  # empty units are draws too
    sp = fits.split_exponential_censored(np.ceil(rng.exponential(20.0, 400)), np.arange(400) % 8, split=35.0, step=1.0)
    assert all(sp[k].units == 8 and math.isnan(sp[k].ci_low) for k in ("tau_a", "tau_b"))
    with pytest.raises(units.TooFewUnits, match="tau_b: 3 independent blocks"):
        units.require(3, "tau_b", "blocks")


#: Intervals of the build that are not (yet) a resampling over units: each a method pattern and why.
#: The test below fails on an interval matching none of them, and on a pattern no interval matches
#: (fixed: remove it).  Issue 48 asks for every one to be brought to the rule.
NOT_RESAMPLED = {
    r"Wilson 95 ?% CI": "a binomial interval over stays or passages pooled over rods (trials taken as independent)",
    r"scipy\.stats\.linregress": "least-squares line over correlated samples (se from residuals)",
    r"^binned mean minus": "binned means' se over correlated samples (said 'optimistic' in the method)",
    r"^WLS line to log\(count\)": "log-linear fit of a histogram with Poisson weights (bins taken as independent)",
    r"^curve_fit of unit-area normal": "least-squares Gaussian of a histogram with Poisson weights",
    r"^Spearman rank correlation; bootstrap over pairs": "stays resampled as independent pairs",
    r"^sample mean; scipy\.stats\.bootstrap": "first exits resampled as independent (one per rod and start)",
    r"width of the fall of ln<tau>": "interpolated from the angles' <tau>, CI from their replicates",
    r"^share of the fall of P\(stay >= split\)": "a ratio of Wilson shares",
}


def _intervals(folder: Path):
    for f in sorted(folder.glob("*.json")):
        for key, m in json.loads(f.read_text())["metrics"].items():
            if not isinstance(m, dict) or m.get("ci_low") is None or m.get("ci_high") is None:
                continue
            if m["ci_high"] <= m["ci_low"]:  # exact numbers: value = both bounds
                continue
            yield f.name, key, m


def _check_folder(folder: Path) -> tuple[list[str], set[str]]:
    bad, used = [], set()
    for name, key, m in _intervals(folder):
        if m.get("units", 0):
            if m["units"] < units.MIN_UNITS:
                bad.append(f"{name}:{key}: an interval on {m['units']} units ({m['n_of']})")
            if "resampled as independent" in m.get("n_of", ""):
                bad.append(f"{name}:{key}: stays resampled as independent ({m['n_of']})")
            continue
        hit = [p for p in NOT_RESAMPLED if re.search(p, m["method"])]
        if not hit:
            bad.append(f"{name}:{key}: an interval with no units named: {m['method'][:120]}")
        used.update(hit)
    return bad, used


@pytest.fixture(scope="module")
def built():
    r = build_in_checkout("scorecard")
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    return ROOT / "results" / "metrics"


def test_no_interval_of_the_build_rests_on_fewer_than_16_units(built):
    """Every metrics file of this checkout's build (every figure target and the sensitivity study):
    an interval resampled over units has at least 16 of them and names them; one that is not a
    resampling is one of NOT_RESAMPLED, each of which is still in use."""
    bad, used = _check_folder(built)
    assert not bad, "\n".join(bad[:40])
    assert set(NOT_RESAMPLED) == used, f"patterns no interval matches any more: {set(NOT_RESAMPLED) - used}"


def test_the_check_catches_an_interval_on_too_few_units(tmp_path):
    m = fits.metric(fits.across_shards(np.arange(20.0), "", "x"), "d")
    few = dict(m, units=4, n_of="independent values (4 rods)")
    unnamed = dict(m, units=0, method="bootstrap of something")
    (tmp_path / "t.json").write_text(json.dumps({"metrics": {"ok": m, "few": few, "unnamed": unnamed}}))
    bad, _ = _check_folder(tmp_path)
    assert len(bad) == 2 and "t.json:few: an interval on 4 units" in bad[0] and "no units named" in bad[1]


def test_the_study_s_tau_a_interval_is_that_of_a_16_block_bootstrap(built):
    """Issue 48's check: at the wall-rule variant (2 rods), the sensitivity study's tau_a interval (blocks
    by the rule) is within 30 % of the width a bootstrap over 16 equal blocks (8 per rod, a length not
    the rule's) of the same stays gives; the 2-rod bootstrap it replaced was 36x narrower."""
    pt = json.loads((ROOT / "results" / "sensitivity" / "points" / "wall_zero_normal.json").read_text())
    m = pt["metrics"]["fig9"]["metrics"]["tau_a_Dl0"]
    assert m["units"] >= units.MIN_UNITS and "blocks" in m["n_of"]
    files = sorted((ROOT / "results" / "analysis").glob("sens_wall_zero_normal_pe13-*.npz"))
    assert len(files) == 1, files
    a = dict(np.load(files[0]))
    span = a["rod_t_last"] - a["rod_t_first"]
    nb = np.full(len(span), 8)
    st = fits.stays_of(a)
    lab = units.block_labels(a["stay_shard"], a["stay_t0"], a["rod_t_first"], span, nb)
    cl = units.block_labels(a["cens_shard"], a["rod_t_last"][a["cens_shard"]] - a["cens_tau"], a["rod_t_first"],
                            span, nb)
    sixteen = fits.Stays(st.tau, lab, st.cens_tau, cl, k=int(nb.sum()), kind="blocks")
    ref = fits.split_exponential_censored(sixteen, split=35.0, step=1.0, bin_width=5.0, n_resamples=1000)["tau_a"]
    assert m["value"] == pytest.approx(ref.value)
    ratio = (m["ci_high"] - m["ci_low"]) / (ref.ci_high - ref.ci_low)
    assert abs(ratio - 1) < 0.3, (m, ref)
