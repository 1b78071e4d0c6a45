"""The readings search (issue 24): a full factorial fixed by the config, the same computation once,
the scorecard's z as its score, fits re-read exactly, a summary that states only what it evaluated,
and the target end to end on the tiny config."""
import copy
import csv
import io
import itertools
import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import yaml

from replicate import analysis, checker, config, events, readings, shards, simio
from replicate.figures import fig9
from replicate.figures.context import MeasureContext
from replicate.readings import rows
from replicate.readings import summary as readings_summary
from replicate.runspec import RunSpec

ROOT = Path(__file__).resolve().parents[1]
FULL = checker.load(yaml.safe_load((ROOT / "config.yaml").read_text()))
CFG = checker.load(
    config.merge(
        yaml.safe_load((ROOT / "config.yaml").read_text()), yaml.safe_load((ROOT / "tests" / "tiny.yaml").read_text())
    )
)


def test_every_combination_of_the_simulation_choices_is_a_cell():
    """Counted against config.yaml's choices: dt x sliding x (excess, zero_normal with each corner
    normal), the corner normal a dimension only under the literal rule (its `applies`)."""
    ch = FULL["choices"]
    walls = [
        (w, c)
        for w in ch["wall_rule"]["search"]
        for c in ch["corner_normal"]["search"]
        if w == "zero_normal" or c == FULL["model"]["corner_normal"]
    ]
    # the realisation: both where the literal rule, a linearised sliding rule and a coarse step hold
    # (issue 36: v_r dt >= 0.1 l_r), else exact
    coarse = FULL["choices"]["head_rule_realisation"]["applies_min"]["model.dt_s"]
    want = {
        (dt, sl, w, c, r)
        for dt, sl, (w, c) in itertools.product(ch["dt_s"]["search"], ch["sliding"]["search"], walls)
        for r in (ch["head_rule_realisation"]["search"]
                  if w == "zero_normal" and sl != "project" and dt >= coarse else ["exact"])
    }
    got = [tuple(c[d] for d in readings.CELL_DIMS) for c in readings.cells(FULL)]
    assert len(got) == len(set(got)) == len(want) == 128 and set(got) == want
    assert sum(c["head_rule_realisation"] == "single_correction" for c in readings.cells(FULL)) == 20
    v_r, l_r = FULL["model"]["v_r_mm_s"], FULL["model"]["l_r_mm"]
    assert any(abs(v_r * dt / l_r - 0.1) < 1e-4 for dt in ch["dt_s"]["search"]) and any(
        abs(v_r * dt / l_r - 0.2) < 1e-4 for dt in ch["dt_s"]["search"]
    )
    assert len(readings.dl_variants(FULL)) == len(ch["length_bounds_mm"]["search"]) * len(
        ch["dt_follows_length"]["search"]
    )


def test_the_analysis_grid_covers_every_combination_once():
    an = FULL["readings"]["analysis"]
    for dt in FULL["readings"]["simulation"]["dt_s"]:
        rec = readings.record_interval(dt, FULL["readings"]["runs"]["frames_s"])
        grid = readings.analysis_grid(FULL, rec)
        covered = [(s["sample_s"], s["min_exit_s"], a["d_c_mm"]) for a in grid for s in a["stands_for"]]
        assert sorted(covered, key=str) == sorted(
            itertools.product(an["sample_s"], map(float, an["min_exit_s"]), map(float, an["d_c_mm"])), key=str
        )
        for a in grid:  # whole frames; "any exit" exactly where no exit length is merged
            assert abs(a["sample_interval_s"] / rec - round(a["sample_interval_s"] / rec)) < 1e-9
            assert (a["merged_exits"] == 0) == (a["min_exit_s"] <= a["sample_interval_s"] + 1e-12)


def test_a_new_searched_analysis_dimension_is_one_entry(monkeypatch):
    """Issue 50: the grid, the key, the tables' columns, the protocol, the statements and the count all
    iterate over the search space, so a searched analysis choice whose value is its config key's own
    (here analysis.contact_rule, two values) is one AnalysisField; the screening, which computes its
    stays under the fields it knows only, refuses it by name instead of ignoring it."""
    from replicate import choices
    from replicate.readings import screening

    extra = choices.AnalysisField("contact_rule", grid="contact_rule", label="contact rule", key=3, column=4)
    space = readings.SearchSpace(readings.CELL_DIMS, readings.DL_DIMS, readings.FITS,
                                 choices.SEARCHED_ANALYSIS + (extra,))
    cfg = copy.deepcopy(FULL)
    cfg["readings"]["analysis"]["contact_rule"] = ["within_db", "head_rule"]
    rec = 0.5
    base, grown = readings.SPACE.grid(cfg, rec), space.grid(cfg, rec)
    assert len(grown) == 2 * len(base)
    assert {a["contact_rule"] for a in grown} == {"within_db", "head_rule"}
    assert [{k: v for k, v in a.items() if k != "contact_rule"} for a in grown[::2]] == base  # the product's order
    cell, a = readings.cells(cfg)[0], grown[1]
    assert space.key(cell, a)[-1] == "head_rule" and space.key(cell, a)[:-1] == readings.SPACE.key(cell, a)
    assert space.columns == readings.SPACE.columns + ("contact_rule",)
    assert space.protocol(a) == dict(readings.SPACE.protocol(a), contact_rule="head_rule")
    assert space.combinations(cfg) == 2 * readings.SPACE.combinations(cfg)
    labels = [(d, v) for d, v, _ in space.values(cfg)]
    assert labels[-2:] == [("contact rule", "within_db"), ("contact rule", "head_rule")]
    test = space.values(cfg)[-1][2]
    assert test(SimpleNamespace(cell=cell, analysis=a), a["stands_for"][0])
    assert not test(SimpleNamespace(cell=cell, analysis=grown[0]), grown[0]["stands_for"][0])
    monkeypatch.setattr(screening, "SPACE", space)
    try:
        screening.stays_grid({"chamber": {"shape": "square", "size_mm": 40.0}}, [], grown, 100.0)
        raise AssertionError("a field the screening does not compute was ignored")
    except ValueError as e:
        assert "['contact_rule']" in str(e)


def test_a_row_that_does_not_match_its_type_is_refused_by_name(tmp_path):
    """The screens' rows at the JSON edge (issue 50, item 2): a field missing or an entry no field names
    stops the job that reads the file, naming the file, the row and the names; a field written only where
    it holds a value (rel_se_main_first: topped-up readings) is left out of the others' bytes."""
    full = dict(screening=0, cell={}, cell_name="c", record_interval_s=0.5, analysis={}, stands_for=[], score={},
                calibration=1.0, tau_of_pe={}, pe37=None, rel_se_main=0.1, n_stays_main=3, n_long_main=1,
                long_rate_main=0.01, rod_s_main=100.0, runs=["a"], topup_lanes=0)
    assert list(rows.Screened.from_dict(full).as_dict()) == list(full)
    topped = rows.Screened.from_dict(full).replace(topup_lanes=4, rel_se_main_first=0.2)
    assert list(topped.as_dict()) == [*full, "rel_se_main_first"]
    f = tmp_path / "s0-dt4.json"
    without_pe37 = {k: v for k, v in full.items() if k != "pe37"}
    for bad, names in ((dict(full, extra=1), "['extra']"), (without_pe37, "['pe37']")):
        f.write_text(json.dumps([full, bad]))
        try:
            rows.load_rows([f], rows.Screened)
            raise AssertionError("a row that does not match its type was read")
        except ValueError as e:
            assert f"{f}, row 1" in str(e) and names in str(e), str(e)


def test_readings_merged_as_one_computation_give_the_same_stays():
    """The merging convention against the stay rule itself: on random sampled records, every grid
    value a distinct analysis stands for finds exactly the stays its representative finds."""
    rng = np.random.default_rng(8)
    rec = 0.5
    grid = readings.analysis_grid(FULL, rec)
    for a in grid:
        si = a["sample_interval_s"]
        t = np.arange(4000) * si + 100.0
        corner = np.repeat(rng.integers(-1, 4, 4000), rng.integers(1, 12, 4000))[:4000]
        ref = events.corner_stays(t, corner, "min_exit", a["min_exit_s"])
        for s in a["stands_for"]:
            other = events.corner_stays(t, corner, "min_exit", s["min_exit_s"])
            assert np.array_equal(other.tau, ref.tau) and np.array_equal(other.start, ref.start)
    # and two analyses kept apart differ somewhere (the grid does not merge too much)
    by_si = {}
    for a in grid:
        by_si.setdefault(round(a["sample_interval_s"], 9), set()).add(a["merged_exits"])
    assert all(len(v) > 1 for v in by_si.values())


def test_screenings_draw_fresh_streams_of_the_same_physics():
    cell = readings.cells(FULL)[5]
    a, b = readings.screening_runs(FULL, cell, 0), readings.screening_runs(FULL, cell, 1)
    assert set(a).isdisjoint(b) and len(a) == len(FULL["readings"]["runs"]["Pe"])
    for (na, sa), (nb, sb) in zip(a.items(), b.items()):
        assert {k: v for k, v in sa.items() if k != "name"} == {k: v for k, v in sb.items() if k != "name"}
    spec = next(iter(a.values()))
    assert spec["model"]["wall_rule"] == cell["wall_rule"] and spec["model"]["corner_normal"] == cell["corner_normal"]
    assert spec["lanes"] * (spec["shard_duration_s"] - FULL["analysis"]["burn_in_s"]) >= 39_000  # 4 x 9800 rod-s


def test_refit_reads_other_fit_methods_exactly(tmp_path):
    """Fig. 9 measured once (every fit method computed) and re-read under each method equals Fig. 9
    measured with that method."""
    cell = {"dt_s": 0.05, "sliding": "slide_excess", "wall_rule": "excess", "corner_normal": "vertex",
            "head_rule_realisation": "exact"}
    runs = readings.refinement_runs(CFG, cell, 2)
    specs = runs["specs"]
    main, dl = runs["roles"]["main"], next(iter(runs["roles"]["dl"].values()))
    A = {}
    for e in (main, dl):
        spec = dict(specs[e], shard_duration_s=1500.0)
        shards.run_shard(RunSpec.from_dict(spec), 0, tmp_path / f"{e}.npz", log=lambda m: None)
        A[e] = analysis.analyse_experiment(spec, [simio.load_npz(tmp_path / f"{e}.npz")], CFG["analysis"])
    by_role = {"rigid": A[main], "fluct": A[dl]}
    an = dict(CFG["analysis"], mixture_bootstrap=10)
    complete = {"roles": {"rigid": main, "fluct": dl}, "experiments": {e: specs[e] for e in (main, dl)}}
    once = fig9.measure(MeasureContext(analysis=dict(an, tau_fit="ml", psi_fit="moments"), **complete), by_role, {})[0]
    for tf, pf in itertools.product(("ml", "loglinear"), ("moments", "lsq")):
        direct = fig9.measure(MeasureContext(analysis=dict(an, tau_fit=tf, psi_fit=pf), **complete), by_role, {})[0]
        re = readings.refit(once, tf, pf)
        for k in ("tau_a_Dl0", "tau_b_Dl3.6", "psi_c_mean_Dl0", "psi_c_sd_Dl3.6"):
            assert (re[k]["value"], re[k]["se"]) == (direct[k]["value"], direct[k]["se"]), (tf, pf, k)


def test_a_topped_up_reading_is_the_screening_of_both_stages_rods_together(tmp_path):
    """The screening's second stage: the rows rescreen() gives a reading above max_rel_se equal those
    screen() gives when its Pe_main run holds the first stage's rods and the top-up's together; the
    readings within it keep their first-stage rows; the top-up is a run of its own (fresh streams)."""
    cfg = copy.deepcopy(CFG)
    group = readings.screening_groups(cfg)[0]
    group = dict(group, cells=group["cells"][:1], runs=group["runs"][:1])
    runs = group["runs"][0]
    loaded = {}
    for e, spec in runs.items():
        shards.run_shard(RunSpec.from_dict(spec), 0, tmp_path / f"{e}.npz", log=lambda m: None)
        loaded[e] = [simio.load_npz(tmp_path / f"{e}.npz")]
    rels = sorted(r.rel_se_main for r in readings.screen(cfg, group, loaded, log=lambda m: None)[0])
    cfg["readings"]["screening"]["max_rel_se"] = thr = (rels[0] + rels[-1]) / 2  # some readings above it, some not
    rows, kept = readings.screen(cfg, group, loaded, log=lambda m: None)
    over = [i for i, r in enumerate(rows) if r.rel_se_main > thr]
    assert over and len(over) < len(rows), [r.rel_se_main for r in rows]
    plan = readings.topup_plan(cfg, rows)
    assert (
        len(plan) == 1
        and plan[0]["run"] not in runs
        and plan[0]["lanes"] == cfg["readings"]["screening"]["topup_max_rod_steps"] // 2000  # rod-steps: 1000 s / 0.5 s
    )
    t = plan[0]
    shards.run_shard(RunSpec.from_dict(t["spec"]), 0, tmp_path / "top.npz", log=lambda m: None)
    top = [simio.load_npz(tmp_path / "top.npz")]
    again = readings.rescreen(cfg, group, rows, kept, plan, {t["run"]: top}, log=lambda m: None)
    main = next(e for e, s in runs.items() if s["Pe"] == cfg["readings"]["runs"]["Pe_main"])
    both, _ = readings.screen(cfg, group, dict(loaded, **{main: loaded[main] + top}), log=lambda m: None)
    for i, (a, r, b) in enumerate(zip(again, rows, both)):
        if i in over:
            assert a.topup_lanes == t["lanes"] and a.rel_se_main_first == r.rel_se_main
            for k in ("tau_of_pe", "pe37", "calibration", "rel_se_main", "n_stays_main", "n_long_main", "rod_s_main"):
                assert getattr(a, k) == getattr(b, k), (i, k)
            assert a.rod_s_main > r.rod_s_main
        else:
            assert a == r


def test_the_plans_ask_for_rods_by_how_far_short_the_worst_is():
    """Top-up: rods x ((rel se / max)^2 x safety) - rods, from the cell's worst reading, capped; a cell
    whose readings all meet it gets none.  Second round: by the nearer of the two tau_b criteria."""
    sc = FULL["readings"]["screening"]
    cell = readings.cells(FULL)[0]
    name = readings.cell_name(FULL, cell)
    row = lambda rel, rep=0: SimpleNamespace(screening=rep, cell_name=name, cell=cell, rel_se_main=rel)  # noqa: E731
    plan = readings.topup_plan(FULL, [row(0.04), row(0.10), row(0.07), row(0.01, 1)])
    assert len(plan) == 1 and plan[0]["worst_rel_se"] == 0.10 and plan[0]["screening"] == 0
    assert plan[0]["lanes"] == math.ceil(sc["lanes"] * 4 * sc["topup_safety"]) - sc["lanes"]
    fine = readings.topup_plan(FULL, [row(math.inf)])[0]  # no error estimate: the cost bound, in shards of 64 rods
    assert fine["lanes"] == sc["topup_max_rod_steps"] // (10000 / 0.005) and fine["spec"]["n_shards"] == 4
    coarse = next(c for c in readings.cells(FULL) if c["dt_s"] == 4.0)
    far_row = SimpleNamespace(screening=0, cell_name=readings.cell_name(FULL, coarse), cell=coarse, rel_se_main=2.0)
    far = readings.topup_plan(FULL, [far_row])
    assert far[0]["lanes"] == sc["topup_max_lanes"] and far[0]["spec"]["lanes"] <= readings.TOPUP_SHARD_LANES
    assert readings.topup_plan(FULL, [row(0.05), row(0.01)]) == []
    ref = FULL["readings"]["refine"]
    short = dict(n_long={"Dl0": 150, "Dl3.6": 400}, rel_se_tau_b={"Dl0": 0.12, "Dl3.6": 0.2})
    assert readings.short_factor(SimpleNamespace(**short), ref) == min(2.0, 1.44)  # Dl3.6 met by its 400 long stays
    assert (
        readings.short_factor(SimpleNamespace(n_long={"Dl0": 0, "Dl3.6": 0}, rel_se_tau_b={"Dl0": None, "Dl3.6": 0.05}),
                              ref)
        == math.inf
    )
    plan_cell = {"cell": cell, "cell_name": name, "lanes": 10, "runs": readings.refinement_runs(FULL, cell, 10)}
    met = SimpleNamespace(**short, statistics_met=True)
    assert readings.refine_more_plan(FULL, [plan_cell], [[met]]) == []
    more = readings.refine_more_plan(FULL, [plan_cell], [[met, SimpleNamespace(**short, statistics_met=False)]])
    assert more[0]["c"] == 0 and more[0]["extra_lanes"] == math.ceil(10 * 1.44 * ref["safety"]) - 10
    assert "circle" not in more[0]["runs"]["roles"] and set(more[0]["adds_to"]) == set(plan_cell["runs"]["specs"]) - {
        plan_cell["runs"]["roles"]["circle"]
    }
    assert set(more[0]["runs"]["specs"]).isdisjoint(plan_cell["runs"]["specs"])


def test_score_is_the_scorecards_z_summed_over_calibration_and_held_out_claims():
    calib, valid = readings.claims(CFG["readings"])
    m = {
        "fig5": {
            "metrics": {
                "mean_tau_Pe13": {"value": 37.0 + 8.0, "se": 0.0, "ci_low": 45.0, "ci_high": 45.0, "n": 1},
                "Pe_at_tau37": {"value": 13.0, "se": 1.3, "ci_low": 10.0, "ci_high": 16.0, "n": 1},
            }
        }
    }
    sc = readings.score(m, calib, valid)
    assert math.isclose(sc["z"]["S_tau_pe13"], 1.0) and math.isclose(sc["z"]["S_pe_at_37s"], 0.0)
    assert math.isclose(sc["calibration"], 1.0) and sc["validation_n"] == 0 and "S_tau_a_dl0" in sc["missing"]
    assert (
        readings.score({}, calib, valid)["calibration"] == math.inf
    )  # a reading without the calibration numbers ranks last


def test_an_ordering_claim_met_by_a_wide_margin_adds_nothing():
    below = {"compare": "below"}
    assert readings.discrepancy(below, -40.0) == 0.0 and readings.discrepancy(below, 2.0) == 4.0
    assert (
        readings.discrepancy({"compare": "above"}, -3.0) == 9.0
        and readings.discrepancy({"compare": "value"}, -3.0) == 9.0
    )


def _fake_rows(cfg, calibrated_when):
    rows = []
    for rep in range(cfg["readings"]["screening"]["repeats"]):
        for cell in readings.cells(cfg):
            rec = readings.record_interval(cell["dt_s"], cfg["readings"]["runs"]["frames_s"])
            for a in readings.analysis_grid(cfg, rec):
                r = SimpleNamespace(screening=rep, cell=cell, record_interval_s=rec, analysis=a,
                                    stands_for=a["stands_for"])
                r.calibration = 0.5 if calibrated_when(rep, r) else 50.0
                rows.append(r)
    return rows


def test_no_reading_statements_need_every_combination_evaluated():
    """"No reading with X calibrates" is printed only when every combination with X was evaluated in
    every screening; a screening that calibrates where the other does not is marked unstable."""
    cfg = copy.deepcopy(CFG)
    cfg["readings"]["calibrated_score"] = 2.0
    rows = _fake_rows(
        cfg,
        lambda rep, r: (
            r.cell["wall_rule"] == "excess"
            and (rep == 0 or r.analysis["sample_interval_s"] == r.record_interval_s)
        ),
    )
    st = {(s["dimension"], s["value"]): s["statement"] for s in readings_summary.value_statements(cfg, rows)}
    assert st[("wall rule", "zero_normal/vertex")].startswith(
        "no reading with wall rule = zero_normal/vertex calibrates ("
    )
    assert st[("wall rule", "excess")].startswith("calibrates in")
    assert st[("sampling (s)", 2.5)].startswith("**unstable**") and st[("sampling (s)", "frames")].startswith(
        "calibrates in"
    )
    missing = [r for r in rows if not (r.screening == 1 and r.cell["corner_normal"] == "per_wall")]
    st = {(s["dimension"], s["value"]): s["statement"] for s in readings_summary.value_statements(cfg, missing)}
    assert st[("wall rule", "zero_normal/per_wall")].startswith("not evaluated in full")
    full = {("wall rule", "excess"), ("wall rule", "zero_normal/vertex")}  # the only values without a per_wall row
    assert all(s.startswith("not evaluated in full") for k, s in st.items() if k not in full)
    assert st[("wall rule", "zero_normal/vertex")].startswith("no reading")


def test_unknown_claim_ids_are_refused():
    base = yaml.safe_load((ROOT / "config.yaml").read_text())
    try:
        checker.load(config.merge(base, {"readings": {"validation": ["S_nope"]}}))
    except config.ConfigError as e:
        assert "config key readings.validation: got 'S_nope', allowed: a claim id" in str(e)
    else:
        raise AssertionError("an unknown claim id must be refused")


def test_readings_target_on_the_tiny_config(tmp_path):
    import subprocess
    import sys

    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        "-s",
        str(ROOT / "Snakefile"),
        "--directory",
        str(tmp_path),
        "--cores",
        "2",
        "readings",
        "--configfile",
        str(ROOT / "config.yaml"),
        str(ROOT / "tests" / "tiny.yaml"),
    ]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    out = tmp_path / "results" / "readings"
    summary = (out / "summary.md").read_text()
    for head in (
        "## Which readings calibrate",
        "### Every value of every choice",
        "## Held-out claims (refined runs only)",
        "Pareto front",
        "## What nothing reconciles",
    ):
        assert head in summary, head
    # table.csv: every combination of the screening's discrete choices, in every screening, once
    table = list(csv.DictReader(io.StringIO((out / "table.csv").read_text())))
    reps = CFG["readings"]["screening"]["repeats"]
    assert sum(len(row["stands_for"].split("; ")) for row in table) == readings.combinations(CFG) * reps
    keys = [
        (
            row["screening"],
            row["dt_s"],
            row["wall_rule"],
            row["corner_normal"],
            row["sample_interval_s"],
            row["merged_exits"],
            row["d_c_mm"],
        )
        for row in table
    ]
    assert len(keys) == len(set(keys))
    # refined.csv: every calibrated reading x D_l variant x fit methods
    refined = list(csv.DictReader(io.StringIO((out / "refined.csv").read_text())))
    n_cal = len({readings.SPACE.key(c["cell"], x["analysis"]) for c in json.loads((out / "calibrated.json").read_text())
                 for x in c["readings"]})
    assert len(refined) == n_cal * len(readings.dl_variants(CFG)) * 4 > 0
    # the screening's second stage: every reading above max_rel_se after the first stage, and only those, evaluated
    # again
    first = [r for p in sorted((out / "screen").glob("*.json")) for r in json.loads(p.read_text())]
    final = [r for p in sorted((out / "screen" / "final").glob("*.json")) for r in json.loads(p.read_text())]
    assert len(first) == len(final) == len(table)
    over = [r["rel_se_main"] > CFG["readings"]["screening"]["max_rel_se"] for r in first]
    assert any(over) and [bool(r["topup_lanes"]) for r in final] == over
    # the refinement's second round: the cells short after the first, their rows from both rounds' rods
    more = json.loads((out / "refine_more.json").read_text())
    assert more and sorted(int(p.stem[4:]) for p in (out / "refined2").glob("cell*.json")) == sorted(
        m["c"] for m in more
    )
    for m in more:
        rows2 = json.loads((out / "refined2" / f"cell{m['c']}.json").read_text())
        assert rows2 and all(r["round"] == 2 and r["lanes"] == m["lanes"] + m["extra_lanes"] for r in rows2)
    assert sum(r["round"] == "2" for r in refined) == sum(
        len(json.loads((out / "refined2" / f"cell{m['c']}.json").read_text())) for m in more
    )
    assert (tmp_path / "results" / "figures" / "readings.png").stat().st_size > 1000
    # the rows are typed (replicate.readings.rows): every file read back and written again has its own bytes
    # (the record's screen digests rest on them), topped-up rows and second-round rows included
    for kind, files in ((rows.Screened, [*(out / "screen").glob("*.json"), *(out / "screen" / "final").glob("*.json")]),
                        (rows.Refined, [*(out / "refined").glob("*.json"), *(out / "refined2").glob("*.json")])):
        assert files
        for f in files:
            typed = rows.load_rows([f], kind)
            assert typed and all(isinstance(r, kind) for r in typed)
            assert json.dumps(rows.dump_rows(typed), indent=2) + "\n" == f.read_text(), f
    best = yaml.safe_load((out / "best_reading.yaml").read_text())
    assert set(best) == {"model", "analysis"} and "corner_normal" in best["model"]
    assert checker.overlay_errors(checker.load(yaml.safe_load((ROOT / "config.yaml").read_text())), best) == []
    # issue 50: a changed model.v_r reruns the coarse-step scan, which simulates the config's rod; nothing else
    # of the built tree reruns it
    def dry(*extra):
        r = subprocess.run(cmd[:9] + ["-n", "coarse_step"] + cmd[10:] + list(extra), capture_output=True, text=True,
                           timeout=300)
        assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
        return r.stdout + r.stderr

    assert "rule coarse_step:" not in dry()
    (tmp_path / "faster.yaml").write_text("model: {v_r_mm_s: 1.9}\n")  # (one more --configfile)
    changed = dry(str(tmp_path / "faster.yaml")).split("rule coarse_step:")
    assert len(changed) == 2 and "Params have changed" in changed[1].split("Job stats")[0], changed[-1][:2000]


def test_pareto_front_is_the_set_no_reading_beats_on_both():
    rng = np.random.default_rng(2)
    rows = [SimpleNamespace(calibration_score=float(c), validation=float(v)) for c, v in rng.integers(0, 30, (300, 2))]
    front = readings_summary.pareto(rows)
    def dominated(r):
        return any(
            o.calibration_score <= r.calibration_score
            and o.validation <= r.validation
            and (o.calibration_score, o.validation) != (r.calibration_score, r.validation)
            for o in rows
        )
    assert {(r.calibration_score, r.validation) for r in front} == {
        (r.calibration_score, r.validation) for r in rows if not dominated(r)
    }
