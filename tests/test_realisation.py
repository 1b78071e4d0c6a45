"""The head rule's two realisations (model.head_rule_realisation, issue 36): the same statistics at the
converged step, on a test that would see a 5 % difference; different ones where a step is coarse."""
import numpy as np

from replicate import dynamics, geometry

SQ = geometry.square(40.0)


#: the literal wall rule, where the realisations differ (under ``excess`` one correction leaves the head
#: inside the wall, never beyond it, so the two realisations take the same steps: bit-identical runs)
LITERAL = {"wall_rule": "zero_normal", "corner_normal": "per_wall"}


def _corner_share(real: str, dt: float, T: float, lanes: int, seed: int = 3, every: int = 200, **rule):
    """Per rod, the share of frames (every ``every`` steps) with the head within d_c = 3 mm of a corner of
    the 40 mm square (Pe 13; the square's corners are its vertices), after a 200 s burn-in."""
    m = dynamics.RodModel.from_peclet(13.0).with_(dt=dt, head_rule_realisation=real, **rule)
    run = dynamics.simulate_lanes(SQ, m, T, np.random.default_rng(seed), lanes, record_interval=every * dt)
    out = []
    for i in range(lanes):
        tr = run.lane(i)
        h = tr.head[tr.t >= 200.0]
        d = np.min(np.linalg.norm(h[:, None, :] - SQ.vertices[None, :, :], axis=-1), axis=1)
        out.append(np.mean(d < 3.0))
    return np.array(out)


def test_the_two_realisations_agree_at_the_converged_step():
    """dt = 0.005 s, the literal rule: the correction's second-order residual is ~(v_r dt)^2 / l ~ 5e-6 mm.
    The paired difference of the rods' corner time shares (the same draws for both) must lie within 2 se,
    and the se must be small enough that a 5 % difference would have shown (se < 2.5 % of the share)."""
    a = _corner_share("exact", 0.005, 3200.0, 64, **LITERAL)
    b = _corner_share("single_correction", 0.005, 3200.0, 64, **LITERAL)
    d = b - a
    se = d.std(ddof=1) / np.sqrt(len(d))
    assert abs(d.mean()) <= 2 * se + 1e-12, (d.mean(), se)
    assert se < 0.025 * a.mean(), (se, a.mean())


def test_the_two_realisations_differ_at_a_coarse_step():
    """v_r dt = 0.2 l_r (dt = 50/29 s), the literal rule: one correction leaves the head off its target by
    a sizeable part of d_c; the two realisations must then give different runs (the choice is not inert)."""
    a = _corner_share("exact", 50.0 / 29.0, 2320 * (50.0 / 29.0), 8, every=1, **LITERAL)  # 4000 s
    b = _corner_share("single_correction", 50.0 / 29.0, 2320 * (50.0 / 29.0), 8, every=1, **LITERAL)
    assert not np.allclose(a, b)
    # under the excess rule the two are the same steps (see LITERAL)
    np.testing.assert_array_equal(_corner_share("exact", 50.0 / 29.0, 2320 * (50.0 / 29.0), 4, every=1),
                                  _corner_share("single_correction", 50.0 / 29.0, 2320 * (50.0 / 29.0), 4, every=1))


def test_the_dt_scan_measures_every_reading_and_step():
    """replicate.dev.dt_scan (the coarse family against dt, docs/model.md) runs: one row per reading,
    sampling and time step, each with <tau>(Pe 13), tau_a, tau_b and the Pe sweep (tiny runs; the numbers
    are not checked here)."""
    from replicate import coarse_step
    from replicate.dev import dt_scan

    scan = dt_scan.scan_of(rods=2, duration=400.0, resamples=50)
    rows = dt_scan.measure(scan)
    assert len(rows) == len(dt_scan.READINGS) * len(coarse_step.SAMPLINGS) * len(scan.dts) == 120
    assert all(np.isfinite(r["tau13"].value) and len(r["means"]) == len(scan.pes) == 4 for r in rows)


def test_the_scan_takes_its_rod_and_its_design_from_the_config():
    """Issue 50: the coarse-step scan simulates config.yaml's rod (a changed model.v_r is simulated, not only
    drawn) and reads every number of its design from the config; the rule's params are exactly what it reads,
    so a change of model.v_r reruns it."""
    import copy

    import yaml

    from replicate import checker, coarse_step
    from replicate.provenance import ROOT

    cfg = checker.load(yaml.safe_load((ROOT / "config.yaml").read_text()))
    scan = coarse_step.Scan.from_config(cfg)
    rule = coarse_step.READINGS[1][1]
    assert scan.rod(13.0, 0.5, rule).v_r == cfg["model"]["v_r_mm_s"]
    faster = copy.deepcopy(cfg)
    faster["model"]["v_r_mm_s"] = 2.0
    faster["analysis"]["d_c_mm"] = 2.5
    faster["coarse_step"]["dt_s"] = {"low": 0.2, "high": 2.0, "steps": 5}
    again = coarse_step.Scan.from_config(faster)
    rod = again.rod(13.0, 0.5, rule)
    assert rod.v_r == 2.0 and rod.D_r == 2.0 / (13.0 * cfg["model"]["l_r_mm"]) and rod.wall_rule == "zero_normal"
    assert again.d_c == 2.5 and again.dts == (0.2, 0.3557, 0.6325, 1.125, 2.0)
    assert coarse_step.Scan.config_part(faster) != coarse_step.Scan.config_part(cfg)
    assert coarse_step.Scan.from_config(coarse_step.Scan.config_part(cfg)) == scan
    unrelated = copy.deepcopy(cfg)
    unrelated["analysis"]["psi_fit"] = "lsq"  # not read by the scan: no rerun
    assert coarse_step.Scan.config_part(unrelated) == coarse_step.Scan.config_part(cfg)
    rules = (ROOT / "workflow" / "rules" / "readings.smk").read_text()
    block = rules[rules.index("rule coarse_step:"):rules.index("rule record_check:")]
    assert "cfg=P.coarse_step_config()," in block and "script:" in block
    assert block.count("cfg") == 1  # nothing of the config reaches the scan but through config_part
    from replicate import workflow_plan

    plan = workflow_plan.build(yaml.safe_load((ROOT / "config.yaml").read_text()), ROOT)
    assert plan.coarse_step_config() == coarse_step.Scan.config_part(plan.cfg)
