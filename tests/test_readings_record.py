"""The readings search's committed record (replicate.readings.record, issue 37): fresh against this
checkout, refused once stale, and its realisation and representative rules on rows made by hand."""

import copy
import json
import shutil

import pytest
import yaml

from replicate import config
from replicate.readings import record

CFG = config.load(yaml.safe_load((record.REPO / "config.yaml").read_text()))


def test_the_committed_record_matches_this_checkout():
    """Fails when the readings configuration or the search's code changed since the record was
    made: run `snakemake --cores 2 readings && python -m replicate.readings.record --commit`."""
    rec = record.load()
    assert rec is not None, f"no record at {record.COMMITTED}"
    assert record.stale_reasons(rec, CFG) == []
    for key in ("commit", "date", "config_hash", "sources_hash"):
        assert rec["provenance"][key]
    assert rec["families"] and rec["search"]["screenings"]


def test_a_stale_record_is_refused(tmp_path, monkeypatch):
    rec = record.load() or {"format": record.FORMAT, "provenance": {
        "config_hash": record.config_hash(CFG), "sources_hash": record.sources_hash()}}
    assert record.stale_reasons(rec, CFG) == [] or record.load() is None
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
    bad = dict(rec, provenance=dict(rec["provenance"], sources_hash="0" * 16))
    live = tmp_path / "results" / record.LIVE
    live.parent.mkdir(parents=True)
    live.write_text(json.dumps(bad))
    monkeypatch.setattr(record, "COMMITTED", tmp_path / "none.json")
    got, source, refused = record.choose(CFG, tmp_path / "results")
    assert got is None and source == "" and refused and "code changed" in refused[0]
    live.write_text(json.dumps(rec))
    got, source, _ = record.choose(CFG, tmp_path / "results")
    assert (got is not None) == (record.stale_reasons(rec, CFG) == [])


def _row(k, dt, sliding, real, cal, sample=1.0, merged=0):
    return {
        "screening": k,
        "cell": {"dt_s": dt, "sliding": sliding, "wall_rule": "zero_normal", "corner_normal": "per_wall",
                 "head_rule_realisation": real},
        "analysis": {"sample_interval_s": sample, "merged_exits": merged, "d_c_mm": 3.0, "min_exit_s": 0.0,
                     "stay_end_rule": "any_exit"},
        "record_interval_s": sample,
        "calibration": cal,
        "tau_of_pe": {"13": {"value": 37.0, "se": 1.0}},
        "pe37": {"value": 13.0, "se": 0.5},
    }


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
    rows[0 + 6]["calibration"] = thr * 2  # slide_excess/exact fails screening 2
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
