"""The readings search's committed record (replicate.records.record, issue 37): fresh against this
checkout, refused once stale, and its realisation and representative rules on rows made by hand."""

import copy
import json
import re
import shutil

import pytest
import yaml

from replicate import checker, provenance, scorecard
from replicate.readings.rows import Screened
from replicate.records import families, record, sealing, verify

CFG = checker.load(yaml.safe_load((record.REPO / "config.yaml").read_text()))


def test_the_committed_record_holds_for_this_checkout():
    """Fails when the readings configuration or the search's code changed since the record was made and
    neither a committed verified entry nor this build's own check (rule record_check, which `snakemake
    all_figures` runs: it reruns part of the search, ~6 min on 2 cores) shows the numbers unmoved.  Where the
    check found them moved: `snakemake --cores 2 readings && python -m replicate.records.record --commit`."""
    rec = record.load()
    assert rec is not None, f"no record at {record.COMMITTED}"
    why = record.stale_reasons(rec, CFG)
    if why:
        check = record.build_check(record.REPO / "results")
        assert check is not None, (why, "no check built: snakemake --cores 2 results/readings/record_check.json")
        checked = record.with_check(rec, check)
        assert checked is not rec, (why, check["status"], check["why"], check["problems"])
        assert record.stale_reasons(checked, CFG) == [], check
    for key in ("commit", "date", "config_hash", "sources_hash"):
        assert rec["provenance"][key]
    assert rec["families"] and rec["search"]["screenings"]


def test_the_builds_own_check_makes_only_its_record_fresh_for_its_checkout(tmp_path, monkeypatch):
    """Issue 50: a check that found the reruns identical makes the committed record fresh for the checkout it
    checked, and for nothing else: not for another record (its seal), not where it found a difference, not
    once the code or the configuration changed again, not where edited by hand."""
    now = record.fingerprints(CFG)
    stale = {"provenance": {"config_hash": "0" * 12, "sources_hash": "0" * 16, "commit": "c" * 40, "date": "d"},
             "family_scenarios": {"provenance": {"config_hash": "0" * 12, "sources_hash": "0" * 16},
                                  "scenarios": {}}}
    committed = tmp_path / "committed.json"
    rec = record.load(record.write(copy.deepcopy(stale), committed))
    monkeypatch.setattr(record, "COMMITTED", committed)
    assert record.stale_reasons(rec, CFG)
    entry = dict(record.verified_entry(rec, CFG, "e" * 40, "2026-12-24", {"family_scenarios": []}, False),
                 automatic=True)
    check = {"status": "identical", "why": "", "problems": [], "entry": entry,
             "record_seal": rec["seal"]["digest"], "fingerprints": now}
    root = tmp_path / "results"
    sealing.write(copy.deepcopy(check), root / record.CHECK)
    got, source, refused = record.choose(CFG, root)
    assert got is not None and "checked by this build" in source and not refused
    assert record.checked_by(got, CFG)["search"]["automatic"] and record.load(committed) == rec  # nothing written
    for name, edit in (("another record", lambda c: c.update(record_seal="f" * 64)),
                       ("a difference", lambda c: c.update(status="differs", problems=["screen s0-dt4 differs"])),
                       ("other code", lambda c: c["entry"]["search"].update(sources_hash="1" * 16)),
                       ("other code, whole build", lambda c: c["entry"]["build"].update(sources_hash="1" * 16))):
        bad = copy.deepcopy(check)
        edit(bad)
        sealing.write(bad, root / record.CHECK)
        got, _, refused = record.choose(CFG, root)
        assert got is None and refused, name
        if name == "a difference":
            assert "differs" in refused[-1] and "s0-dt4" in refused[-1]
    path = sealing.write(copy.deepcopy(check), root / record.CHECK)
    path.write_text(path.read_text().replace('"identical"', '"identical" '))  # still JSON, still "identical"
    assert record.choose(CFG, root)[0] is not None  # whitespace is no edit of the content
    path.write_text(path.read_text().replace('"2026-12-24"', '"2026-12-25"'))
    got, _, refused = record.choose(CFG, root)
    assert got is None and any("does not match its seal" in r for r in refused)


def test_the_check_says_why_it_did_not_rerun(tmp_path, monkeypatch):
    """verify.check writes its status quickly, with no rerun, where the record is fresh, where the build's
    configuration is not config.yaml's, and where fingerprinted files have uncommitted changes."""
    ran = []
    monkeypatch.setattr(verify, "rerun_and_compare", lambda *a, **k: ran.append(a) or [])
    out = tmp_path / "check.json"
    fresh = record.load()
    if fresh is not None and not record.stale_reasons(fresh, CFG):
        assert verify.check(CFG, out)["status"] == "not needed"
    cfg2 = copy.deepcopy(CFG)
    cfg2["seed"] = CFG["seed"] + 1
    got = verify.check(cfg2, out)
    assert got["status"] == "not checked" and "not config.yaml's" in got["why"]
    monkeypatch.setattr(record, "stale_reasons", lambda rec, cfg: ["the search's code changed"])
    monkeypatch.setattr(record, "uncommitted", lambda repo=None: ["src/replicate/geometry.py"])
    got = verify.check(CFG, out)
    assert got["status"] == "not checked" and "src/replicate/geometry.py" in got["why"]
    assert sealing.load(out)["status"] == "not checked" and not ran
    monkeypatch.setattr(record, "uncommitted", lambda repo=None: [])
    monkeypatch.setattr(verify, "rerun_and_compare", lambda *a, **k: ran.append(a) or ["screen s0-dt4: differs"])
    got = verify.check(CFG, out)
    assert got["status"] == "differs" and got["entry"] is None and len(ran) == 1
    # the checkout changed while the reruns ran: their outcome is not this checkout's
    calls = []
    monkeypatch.setattr(record, "fingerprints", lambda cfg, repo=None: calls.append(1) or {"a": len(calls)})
    monkeypatch.setattr(verify, "rerun_and_compare", lambda *a, **k: [])
    got = verify.check(CFG, out)
    assert got["status"] == "not checked" and "changed while" in got["why"] and got["entry"] is None
    # a file outside the fingerprints edited meanwhile (a test: git_commit says "-dirty") changes nothing
    monkeypatch.setattr(record, "fingerprints", lambda cfg, repo=None: {"a": 1})
    heads = iter(["c" * 40, "c" * 40 + "-dirty"])
    monkeypatch.setattr(verify.provenance, "git_commit", lambda: next(heads, "c" * 40 + "-dirty"))
    monkeypatch.setattr(record, "verified_entry", lambda *a, **k: {"search": {}, "build": {}})
    got = verify.check(CFG, out)
    assert got["status"] == "identical", got


def test_a_stale_record_is_refused(tmp_path, monkeypatch):
    rec = {"format": record.FORMAT, "provenance": {"config_hash": record.config_hash(CFG),
                                                    "sources_hash": record.sources_hash()}}
    assert record.stale_reasons(rec, CFG) == []  # made for this checkout (the committed one may need its check)
    # another readings configuration
    cfg2 = copy.deepcopy(CFG)
    cfg2["readings"]["calibrated_score"] = CFG["readings"]["calibrated_score"] + 1
    assert any("configuration" in r for r in record.stale_reasons(rec, cfg2))
    # the search's code changed: a byte of one of its modules
    files = record.source_files()
    orig = record.sources_hash(files)
    copies = []
    for f in files:
        c = tmp_path / f.relative_to(record.REPO)
        c.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(f, c)
        copies.append(c)
    monkeypatch.setattr(record, "REPO", tmp_path)
    assert record.sources_hash(copies) == orig  # the same paths and bytes: the same hash, wherever the checkout
    copies[0].write_text(copies[0].read_text() + "\n# changed\n")
    assert record.sources_hash(copies) != orig
    monkeypatch.undo()
    # the article's choice: a stale live record and a stale committed one are both refused
    bad = dict(rec, provenance=dict(rec["provenance"], sources_hash="0" * 16), verified=[])  # no check binds it
    live = tmp_path / "results" / record.LIVE
    live.parent.mkdir(parents=True)
    record.write(bad, live)
    monkeypatch.setattr(record, "COMMITTED", tmp_path / "none.json")
    got, source, refused = record.choose(CFG, tmp_path / "results")
    assert got is None and source == "" and refused and "code changed" in refused[0]
    record.write(rec, live)
    got, source, _ = record.choose(CFG, tmp_path / "results")
    assert got is not None and source.startswith("live search")


def _row(k, dt, sliding, real, cal, sample=1.0, merged=0):
    cell = {"dt_s": dt, "sliding": sliding, "wall_rule": "zero_normal", "corner_normal": "per_wall",
            "head_rule_realisation": real}
    return Screened(
        screening=k, cell=cell, cell_name=f"dt{dt:g}-{sliding}-{real}", record_interval_s=sample,
        analysis={"sample_interval_s": sample, "stay_end_rule": "any_exit", "min_exit_s": 0.0, "d_c_mm": 3.0,
                  "merged_exits": merged},
        stands_for=[], score={}, calibration=cal, tau_of_pe={"13": {"value": 37.0, "se": 1.0}},
        pe37={"value": 13.0, "se": 0.5}, rel_se_main=0.05, n_stays_main=100, n_long_main=10, long_rate_main=1e-3,
        rod_s_main=1e4, runs=[])


def test_which_realisation_a_calibrated_reading_needs():
    thr = CFG["readings"]["calibrated_score"]
    rows = []
    for k in (0, 1):
        rows += [_row(k, 2.0, "slide_excess", "exact", thr / 2), _row(k, 2.0, "slide_excess", "single_correction",
                                                                         thr * 5),
                 _row(k, 2.0, "slide_all", "exact", thr / 3), _row(k, 2.0, "slide_all", "single_correction", thr / 4),
                 _row(k, 4.0, "slide_all", "exact", thr * 9), _row(k, 4.0, "slide_all", "single_correction", thr / 5)]
    needs = record.realisation_needs(CFG, rows)
    (fam,) = needs
    for k in ("0", "1"):
        assert needs[fam][k] == {"either": 1, "exact": 1, "single_correction": 1}
    # the representative: calibrated in every screening, lowest worst calibration sum
    rows[0 + 6] = rows[0 + 6].replace(calibration=thr * 2)  # slide_excess/exact fails screening 2
    rep = record.representative(CFG, rows, fam)
    assert rep["cell"]["sliding"] == "slide_all" and rep["cell"]["dt_s"] == 4.0
    assert rep["calibration"] == [thr / 5, thr / 5]


@pytest.mark.parametrize("missing", ["format", "provenance"])
def test_a_damaged_record_is_refused(missing):
    rec = {"format": record.FORMAT, "provenance": {"config_hash": record.config_hash(CFG),
                                                    "sources_hash": record.sources_hash()}}
    assert record.stale_reasons(rec, CFG) == []
    rec.pop(missing)
    assert record.stale_reasons(rec, CFG)


def test_family_protocols_are_the_records_representatives():
    """Every family with a representative in the committed record has its scenario declared in
    config.yaml, and the protocol file is what replicate.records.families makes of it (regenerate:
    python -m replicate.records.families --write)."""
    rec = record.load()
    want = families.expected(CFG, rec)
    assert want, "the record has no family with a representative"
    assert sorted(families.declared(CFG)) == sorted(want)
    for name, (group, over) in want.items():
        got = yaml.safe_load((families.FOLDER / f"{name}.yaml").read_text())
        assert got == json.loads(json.dumps(over)), name
        dt = over["model"]["dt_s"]
        assert dt == next(f for f in rec["families"] if f["group"] == group)["representative"]["cell"]["dt_s"]


def test_family_protocol_frames_are_whole_steps():
    """A coarse reading's protocol makes every frame a whole number of its steps, and its sampling a
    whole number of the frames, so that the scenario builds (the checker plans it)."""
    from replicate.base import multiple

    rep = {"protocol": {"model": {"dt_s": 0.86207}, "analysis": {"sample_interval_s": 2.58621}}}
    over = families.protocol(CFG, rep)
    for name, e in over["experiments"].items():
        assert multiple(e["record_interval_s"], 0.86207) and multiple(2.58621, e["record_interval_s"]), name
    assert multiple(over["targets"]["fig4d"]["duration_s"] / 600, 0.86207)
    assert "record_interval_s" not in over["targets"].get("corner_escapes", {})  # its own dt study keeps its frames


def test_the_record_holds_every_family_scenarios_scorecard():
    fam = record.load().get("family_scenarios")
    assert fam, "no family scenarios in the record: python -m replicate.records.families --build ..."
    assert sorted(fam["scenarios"]) == sorted(families.declared(CFG))
    for name, s in fam["scenarios"].items():
        assert s["claims"] and s["metrics_digest"], name
        assert {c["verdict"] for c in s["claims"]} <= set(scorecard.VERDICTS), name
        assert any(c["verdict"] == scorecard.REPRODUCED for c in s["claims"]), name  # the model checks, at least
    assert not fam["provenance"]["commit"].endswith("-dirty")


def test_a_verified_entry_makes_only_its_checkout_fresh():
    now = record.fingerprints(CFG)
    rec = {"format": record.FORMAT,
           "provenance": {"config_hash": "0" * 12, "sources_hash": "0" * 16},
           "family_scenarios": {"provenance": {"config_hash": "0" * 12, "sources_hash": "0" * 16}}}
    why = record.stale_reasons(rec, CFG)
    assert any("search's code" in w for w in why) and any("family scenarios were built" in w for w in why)
    bound = record.compared(rec, {})
    rec["verified"] = [{"search": now["search"], "build": dict(now["build"], sources_hash="1" * 16),
                        "compared": bound}]
    why = record.stale_reasons(rec, CFG)
    assert not any("search" in w for w in why) and any("family scenarios were built" in w for w in why)
    rec["verified"].append({"search": now["search"], "build": now["build"], "compared": bound})
    assert record.stale_reasons(rec, CFG) == []
    # issue 51: an entry that names nothing it compared (written by hand) makes nothing fresh
    rec["verified"] = [{"search": now["search"], "build": now["build"]}]
    assert record.stale_reasons(rec, CFG)


def test_an_entry_binds_what_it_compared():
    """Issue 51: a verified entry is honoured while the record holds what the check compared; a screen digest,
    the coarse-step part or a family scenario's metrics changed afterwards unbinds it."""
    now = record.fingerprints(CFG)
    rec = {"format": record.FORMAT, "provenance": {"config_hash": "0" * 12, "sources_hash": "0" * 16},
           "screen_digests": {"s0-dt4": "a" * 16}, "coarse_step": {"metrics": {"m": 1.0}},
           "family_scenarios": {"provenance": {"config_hash": "0" * 12, "sources_hash": "0" * 16},
                                "scenarios": {"fam": {"metrics_digest": {"fig5": "b" * 12}}}}}
    reran = {"screen": ["s0-dt4"], "coarse_step": True, "family_scenarios": ["fam"]}
    rec["verified"] = [record.verified_entry(rec, CFG, "c" * 40, "2026-12-24", reran, False)]
    assert record.stale_reasons(rec, CFG) == []
    for edit in (lambda r: r["screen_digests"].update({"s0-dt4": "d" * 16}),
                 lambda r: r["coarse_step"]["metrics"].update({"m": 2.0}),
                 lambda r: r["family_scenarios"]["scenarios"]["fam"]["metrics_digest"].update({"fig5": "e" * 12})):
        bad = copy.deepcopy(rec)
        edit(bad)
        assert record.stale_reasons(bad, CFG), edit
    assert now["search"] == rec["verified"][0]["search"]


def test_a_record_edited_by_hand_or_damaged_is_refused_by_name(tmp_path):
    """Issue 51: a number, a verdict or a verified entry edited by hand (every hash untouched) no longer matches
    the seal; a record cut short, empty, not UTF-8, a JSON list, with a duplicate key or a non-finite number is
    refused naming the file; the article's choice says why."""
    rec = {"format": record.FORMAT, "provenance": {"config_hash": record.config_hash(CFG),
                                                    "sources_hash": record.sources_hash()},
           "search": {"stable": 4343}}
    path = record.write(copy.deepcopy(rec), tmp_path / "r.json")
    assert record.load(path)["search"]["stable"] == 4343
    text = path.read_text()
    cases = {"edited number": text.replace("4343", "4344"),
             "added entry": text.replace('"search": {', '"verified": [{"commit": "fffffff"}], "search": {'),
             "cut short": text[: len(text) // 2], "empty": "", "a list": "[1, 2]",
             "duplicate key": '{"a": 1, "a": 2}', "not finite": '{"a": NaN}'}
    words = {"edited number": "does not match its seal", "added entry": "does not match its seal",
             "cut short": "not JSON", "empty": "empty", "a list": "a JSON list", "duplicate key": "duplicate key",
             "not finite": "non-finite"}
    for name, body in cases.items():
        path.write_text(body)
        with pytest.raises(record.RecordError, match=words[name]) as err:
            record.load(path)
        assert str(path) in str(err.value), name
    path.write_bytes(b"\xff\xfe{}")
    with pytest.raises(record.RecordError, match="not UTF-8"):
        record.load(path)
    live = tmp_path / "results" / record.LIVE
    live.parent.mkdir(parents=True)
    live.write_text(text.replace("4343", "1"))
    got, _, refused = record.choose(CFG, tmp_path / "results")
    assert any("does not match its seal" in r for r in refused)


def test_the_check_sees_a_changed_output(tmp_path):
    """replicate.records.verify.compare: identical reruns pass, one changed byte or number does not."""
    res = tmp_path / "results"
    (res / "readings" / "screen").mkdir(parents=True)
    (res / "readings" / "screen" / "s0-dt4.json").write_text("[1.0]\n")
    scan = {"readings": ["a"], "dts": [1.0], "Pe": [13.0], "bands": {}, "window": [1, 2], "git_commit": "x",
            "metrics": {"m": {"value": 1.5, "ci_low": 1.0, "ci_high": 2.0, "se": 0.1, "n": 3}}}
    (res / "readings" / "coarse_step.json").write_text(json.dumps(scan))
    met = res / "scenarios" / "fam" / "metrics"
    met.mkdir(parents=True)
    (met / "fig5.json").write_text(json.dumps({"metrics": {"tau": 1.0}, "git_commit": "y"}))
    rec = {"screen_digests": {"s0-dt4": record.file_digest(res / "readings" / "screen" / "s0-dt4.json")},
           "coarse_step": record.coarse_step_summary(scan),
           "family_scenarios": {"scenarios": {"fam": {"metrics_digest": {"fig5": provenance.digest({"tau": 1.0})}}}}}
    assert verify.compare(rec, tmp_path, ("s0-dt4",), "fam") == []
    (res / "readings" / "screen" / "s0-dt4.json").write_text("[1.0000001]\n")
    (met / "fig5.json").write_text(json.dumps({"metrics": {"tau": 1.1}, "git_commit": "y"}))
    scan["metrics"]["m"]["value"] = 1.6
    (res / "readings" / "coarse_step.json").write_text(json.dumps(scan))
    got = verify.compare(rec, tmp_path, ("s0-dt4",), "fam")
    assert len(got) == 3 and "screen s0-dt4" in got[0] and "coarse_step.metrics" in got[1] and "fig5" in got[2]


def test_a_rebuild_compares_the_search_without_its_job_seconds():
    """verify's rebuild from the search's own files compares every number of the record; the search's
    job seconds (search.job_s) are a timing of the machine and are left out, nothing else is."""
    rec = {"search": {"cells": 256, "rows": 9, "job_s": {"total": 10.0}}, "stages": ["x"]}
    assert verify._content(rec, "search") == {"cells": 256, "rows": 9}
    assert verify._content(dict(rec, search=dict(rec["search"], job_s={"total": 99.0})), "search") == \
        verify._content(rec, "search")
    assert verify._content(dict(rec, search=dict(rec["search"], rows=10)), "search") != verify._content(rec, "search")
    assert verify._content(rec, "stages") == ["x"] and rec["search"]["job_s"] == {"total": 10.0}  # not changed


def _rule_blocks(text: str) -> list[tuple[str, dict]]:
    """(name, {section: its text}) of every rule and checkpoint of a .smk file's text."""
    keys = ("input", "output", "log", "benchmark", "params", "script", "shell", "run", "threads", "resources",
            "priority", "wildcard_constraints", "message", "localrule", "name", "default_target", "retries")
    lines, out, i = text.splitlines(), [], 0
    while i < len(lines):
        m = re.match(r"^(\s*)(rule|checkpoint)\s*(\w*)\s*:", lines[i])
        i += 1
        if not m:
            continue
        ind, secs, cur = len(m.group(1)), {}, None
        while i < len(lines) and (not lines[i].strip() or len(lines[i]) - len(lines[i].lstrip()) > ind):
            k = re.match(r"^\s*(\w+):\s*(.*)$", lines[i])
            if k and k.group(1) in keys and len(lines[i]) - len(lines[i].lstrip()) == ind + 4:
                cur, secs[k.group(1)] = k.group(1), k.group(2) + "\n"
            elif cur:
                secs[cur] += lines[i] + "\n"
            i += 1
        out.append((m.group(3) or secs.get("name", "").strip(), secs))
    return out


def test_the_family_fingerprint_leaves_out_only_code_that_writes_no_number():
    """Issue 50: a change to code that only draws, renders or reports (the drawings, the article, the
    typesetting, dev/) does not make the record stale.  That is sound where no rule running a script outside
    record.NUMBER_SCRIPTS writes anything but figures, movies, reports, a scenario's overrides file or this
    check's file, and the code the numbers depend on imports none of the rest by name at run time (a drawing
    is imported by name only to draw, after the numbers are written)."""
    writes_no_number = re.compile(r"/(figures|reports|movies)/|overrides\.yaml$|readings/record_check\.json$")
    seen = set()
    for f in sorted((record.REPO / "workflow" / "rules").glob("*.smk")):
        for name, secs in _rule_blocks(f.read_text()):
            scripts = re.findall(r"scripts/([\w.]+)", secs.get("script", ""))
            seen.update(scripts)
            if not scripts or scripts[0] in record.NUMBER_SCRIPTS:
                continue
            outs = [o for o in re.findall(r"\"([^\"]+)\"", re.sub(r"#.*", "", secs.get("output", "")))
                    if re.match(r"(\{root\}|results)/", o)]  # the paths (not a report()'s caption, its category)
            assert outs, (f.name, name)
            bad = [o for o in outs if not writes_no_number.search(o)]
            assert not bad, f"{f.name} rule {name} runs {scripts[0]}, outside NUMBER_SCRIPTS, and writes {bad}"
    assert set(record.NUMBER_SCRIPTS) <= seen, set(record.NUMBER_SCRIPTS) - seen
    files = set(record.build_files())
    rel = {str(p.relative_to(record.REPO)) for p in files}
    for kept in ("src/replicate/dynamics/lanes.py", "src/replicate/events.py", "src/replicate/scorecard.py",
                 "src/replicate/figures/fig9.py", "src/replicate/batching.py", "workflow/scripts/measure.py",
                 "workflow/rules/report.smk", "workflow/paper_values.yaml"):
        assert kept in rel, kept
    for left in ("src/replicate/article.py", "src/replicate/typeset.py", "src/replicate/drawings/fig9.py",
                 "src/replicate/dev/bench.py", "src/replicate/records/verify.py", "workflow/scripts/plot.py",
                 "workflow/scripts/article.py", "workflow/scripts/record_check.py"):
        assert left not in rel, left
    for f in files:
        if f.suffix == ".py" and "src/replicate" in str(f):
            for m in re.findall(r"import_module\((f?)\"([^\"]+)\"", f.read_text()):
                assert m[0] == "" or "drawings" in m[1], (f, m)  # named at run time: a drawing only
