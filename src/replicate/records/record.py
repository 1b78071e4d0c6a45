"""The readings search's record: the numbers the article uses from the last full search, with what
they were made from, committed at ``workflow/records/readings.json``.

The search takes over an hour on two cores, so it is outside ``all_figures`` and CI; the article
reads its conclusions from the live results where they are built and fresh, else from this record.
The record plays the part a data archive plays for a published workflow: one generated file,
committed on purpose, refreshed by one command::

    snakemake --cores 2 readings && python -m replicate.records.record --commit

It can not go stale silently.  It stores two fingerprints, and :func:`stale_reasons` recomputes both
from the checkout: ``config_hash``, the digest of the configuration the search's jobs receive
(:data:`CONFIG_KEYS`, the same sections as the workflow's ``WorkflowPlan.readings_cfg``), and ``sources_hash``,
the SHA-256 of every source file the search's scripts import (``provenance.sources``, the same set
the rules list as inputs).  Any change to either makes the article refuse the record (it says so)
and ``tests/test_readings_record.py`` fail, until the search is run again and the record refreshed.

Two more parts, each with its own fingerprints.  ``family_scenarios`` (:func:`family_part`): the
scorecard of each family's scenario built whole (replicate.records.families), fingerprinted by the
whole configuration and every file a whole build reads (:func:`build_files`).  ``verified``
(replicate.records.verify): a change of code or configuration that does not move the numbers need
not rerun the three-hour search; the check reruns a fixed part of it (screening jobs, the coarse-step
scan, one family scenario) in a clean worktree at the new commit and, where every rerun output is
bit-identical to the record's digests, adds an entry binding the new fingerprints to the record.
The record is fresh where its fingerprints, or a verified entry's, are this checkout's; the entry
says what was rerun, so the article can say how far the record was checked, and what it compared
(:func:`compared`), so that it binds only the record it checked.  Every writer seals the record
(:func:`write`, :func:`seal`: the digest of its content), and :func:`load` refuses, by name, a record
edited outside these tools or damaged (issue 51).

What the record holds (:func:`build`), each from the search's own tables by the summary's own code
(:mod:`replicate.readings.summary`): the space and the counts; every family of readings
(:func:`summary.group_of`: step class, sampling, end of a stay) with its calibrated readings per
screening, the held-out claims its refined readings reproduce, and its representative chosen by a
rule fixed before looking (:func:`representative`); which realisation of the head rule each
calibrated coarse reading needs (:func:`realisation_needs`); the held-out claims no calibrated
reading reproduces.
"""
from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import sys
from pathlib import Path

import yaml

from .. import checker, provenance, readings
from ..readings import summary
from ..readings.rows import Refined, Screened, load_rows
from . import families as family_scenarios
from . import sealing
from .fingerprints import (  # noqa: F401 (the record's API: the rules and tests read them here)
    BUILD_FILES,
    BUILD_SUFFIXES,
    BUILD_TREES,
    NUMBER_SCRIPTS,
    NUMBER_TREES,
    SCRIPTS,
    build_files,
    number_code,
    uncommitted,
)
from .sealing import FORMAT, RecordError, content_digest, seal  # noqa: F401 (the record's API)

#: the commands that refresh the record in full, and its family part (a record keeps the one it was made by:
#: the committed record's name replicate.readings.*, where these tools lived before issue 50 moved them)
REFRESH = "snakemake --cores 2 readings && python -m replicate.records.record --commit"
FAMILIES_REFRESH = ("python -m replicate.records.families --build --cores 2 && "
                    "python -m replicate.records.record --families --commit")

#: the configuration the search's jobs receive (replicate.workflow_plan: WorkflowPlan.readings_cfg) and the coarse-step
#: scan's (replicate.coarse_step, whose numbers the record holds too); the record's config_hash is their digest
CONFIG_KEYS = ("seed", "model", "analysis", "chambers", "readings", "choices", "targets", "coarse_step")
REPO = provenance.PACKAGE.parents[1]
COMMITTED = REPO / "workflow" / "records" / "readings.json"
LIVE = "readings/record.json"  # under a results root
#: the build's own check of the committed record, under a results root (rule record_check,
#: replicate.records.verify.check; issue 50)
CHECK = "readings/record_check.json"



def config_hash(cfg: dict) -> str:
    return provenance.digest({k: cfg[k] for k in CONFIG_KEYS})


def build_config_hash(cfg: dict) -> str:
    """The digest of the whole validated configuration (a whole build reads all of it)."""
    return provenance.digest(cfg)


def build_sources_hash(repo: Path | None = None) -> str:
    return sources_hash(build_files(repo), repo)


def fingerprints(cfg: dict, repo: Path | None = None) -> dict:
    """This checkout's fingerprints of the search part and of the family scenarios' part."""
    return {"search": {"config_hash": config_hash(cfg), "sources_hash": sources_hash()},
            "build": {"config_hash": build_config_hash(cfg), "sources_hash": build_sources_hash(repo)}}


def file_digest(path: Path | str) -> str:
    """SHA-256 (first 16 hex digits) of a file's bytes: how a rerun output is compared with the record's."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


def source_files() -> list[Path]:
    scripts = [REPO / "workflow" / "scripts" / s for s in SCRIPTS]
    found = {Path(p) for p in provenance.sources(*scripts)} | set(scripts) | {Path(__file__).resolve()}
    return sorted(found)


def sources_hash(files: list[Path] | None = None, repo: Path | None = None) -> str:
    """SHA-256 (first 16 hex digits) over each source file's path relative to the repository (``repo``,
    default this one) and its bytes, in sorted order."""
    repo = REPO if repo is None else repo
    h = hashlib.sha256()
    for f in files if files is not None else source_files():
        h.update(str(Path(f).resolve().relative_to(repo.resolve())).encode() + b"\0" + Path(f).read_bytes() + b"\0")
    return h.hexdigest()[:16]


def _flat_key(r: dict) -> tuple:
    """A reading's key without the head rule's realisation: the twin under the other realisation."""
    return readings.reading_key(r, without=("head_rule_realisation",))


def _realisation(r: dict) -> str:
    return r.cell.get("head_rule_realisation", "exact")


def realisation_needs(cfg: dict, screened: list[Screened]) -> dict:
    """For every reading calibrated in a screening whose cell was run under both realisations of the
    head rule (coarse steps, the literal wall rule, slide_excess / slide_all: readings.cells), whether
    its twin under the other realisation (every other choice the same, the same screening) calibrates
    too: 'either', or the one it needs.  Counts per family and screening."""
    thr = cfg["readings"]["calibrated_score"]
    out: dict = {}
    for k, rows in sorted(summary.by_screening(screened).items()):
        by = {(_flat_key(r), _realisation(r)): r for r in rows}
        for r in rows:
            twin = by.get((_flat_key(r), "single_correction" if _realisation(r) == "exact" else "exact"))
            if twin is None or r.calibration > thr or (_realisation(r) != "exact" and twin.calibration <= thr):
                continue  # no twin; not calibrated; a pair calibrated under both is counted once (from exact)
            need = "either" if twin.calibration <= thr else _realisation(r)
            fam = out.setdefault(summary.group_of(cfg, r), {})
            fam.setdefault(str(k), {"either": 0, "exact": 0, "single_correction": 0})[need] += 1
    return out


def representative(cfg: dict, screened: list[Screened], family: str) -> dict | None:
    """The family's representative, by a rule fixed before looking at the results: among its readings
    calibrated in every screening, the lowest of the largest calibration sum of z^2 over the
    screenings (a reading must calibrate in each); ties broken by the reading key.  None where no
    reading of the family calibrates in every screening."""
    thr = cfg["readings"]["calibrated_score"]
    per = summary.by_screening(screened)
    keyed = {k: {readings.reading_key(r): r for r in rows} for k, rows in per.items()}
    best = None
    for key, r in keyed.get(0, {}).items():
        if summary.group_of(cfg, r) != family:
            continue
        rows = [keyed[k].get(key) for k in keyed]
        if any(x is None or x.calibration > thr for x in rows):
            continue
        worst = max(x.calibration for x in rows)
        if best is None or (worst, key) < (best[0], best[1]):
            best = (worst, key, r, rows)
    if best is None:
        return None
    worst, key, r, rows = best
    return {
        "describe": summary.describe_reading(cfg, r),
        "cell": r.cell,
        "analysis": {k: r.analysis[k] for k in readings.SPACE.fields},
        "calibration": [x.calibration for x in rows],
        "tau_pe13": [x.tau_of_pe.get(f"{cfg['readings']['runs']['Pe_main']:g}") for x in rows],
        "pe37": [x.pe37 for x in rows],
        "protocol": readings.as_protocol(cfg, r),
    }


def _refined_of(refined: list[Refined], rep: dict) -> list[Refined]:
    key = readings.SPACE.key(rep["cell"], rep["analysis"])
    return [r for r in refined if readings.reading_key(r) == key]


def families(cfg: dict, screened: list[Screened], refined: list[Refined], valid: list[dict]) -> list[dict]:
    """Every family of the design: its counts (summary.groups), the held-out claims its refined
    evaluations reproduce (reproducing / evaluated), its representative and that reading's own
    held-out verdicts at the default D_l variant and fit methods."""
    needs = realisation_needs(cfg, screened)
    ids = [c["id"] for c in valid]
    out = []
    for g in summary.groups(cfg, screened):
        mine = [r for r in refined if summary.group_of(cfg, r) == g["group"]]
        held = {c: [sum(r.score["verdicts"].get(c) == "reproduced" for r in mine), len(mine)] for c in ids}
        rep = representative(cfg, screened, g["group"])
        if rep is not None:
            own = [r for r in _refined_of(refined, rep) if r.tau_fit == cfg["analysis"]["tau_fit"]
                   and r.psi_fit == cfg["analysis"]["psi_fit"]]
            first = sorted(own, key=lambda r: str(r.dl))[:1]
            rep["heldout"] = {c: first[0].score["verdicts"].get(c) for c in ids} if first else {}
            rep["numbers"] = first[0].numbers if first else {}
            rep["dl"] = first[0].dl if first else None
        out.append(dict(g, heldout=held, realisation_needs=needs.get(g["group"], {}), representative=rep))
    return out


def build(cfg: dict, screened: list[Screened], refined: list[Refined]) -> dict:
    """The record of a finished search (rows as the readings rule reads them)."""
    calib, valid = readings.claims(cfg["readings"])
    per = summary.by_screening(screened)
    thr = cfg["readings"]["calibrated_score"]
    cal = {k: {readings.reading_key(r) for r in rows if r.calibration <= thr} for k, rows in per.items()}
    never = [c["id"] for c in valid if not any(r.score["verdicts"].get(c["id"]) == "reproduced" for r in refined)]
    _, best = summary.markdown(cfg, screened, refined)
    return {
        "format": FORMAT,
        "what": "the readings search's numbers the article uses (replicate.records.record)",
        "stages": ["screening", "refinement"],
        "provenance": {
            "commit": provenance.git_commit(),
            "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "config_hash": config_hash(cfg),
            "sources_hash": sources_hash(),
            "sources": [str(f.relative_to(REPO)) for f in source_files()],
            "refresh": REFRESH,
        },
        "search": {
            "cells": len(readings.cells(cfg)),
            "combinations": readings.combinations(cfg),
            "screenings": [{"readings": len(per[k]), "calibrated": len(cal[k])} for k in sorted(per)],
            "stable": len(set.intersection(*cal.values())) if cal else 0,
            "any": len(set.union(*cal.values())) if cal else 0,
            "refined_evaluations": len(refined),
            "calibration_claims": [c["id"] for c in calib],
            "heldout_claims": [c["id"] for c in valid],
            "calibrated_score": thr,
        },
        "families": families(cfg, screened, refined, valid),
        "heldout": summary.heldout(cfg, refined, valid),
        "nothing_reproduces": never,
        "best_by_calibration": summary.describe_reading(cfg, best) if best else None,
    }


def coarse_step_summary(scan: dict) -> dict:
    """What the record keeps of the coarse-step scan (replicate.coarse_step): its readings, steps, the
    calibration window per reading and the four numbers per (reading, dt) with their CIs."""
    keep = ("value", "ci_low", "ci_high", "se", "n")
    return {"readings": scan["readings"], "dts": scan["dts"], "Pe": scan["Pe"], "bands": scan["bands"],
            "window": scan["window"], "git_commit": scan["git_commit"],
            "metrics": {k: {f: m.get(f) for f in keep} for k, m in scan["metrics"].items()}}


def job_seconds(folder: Path | str) -> dict:
    """The search's job time (s, Snakemake's benchmark files under ``folder``): total and per stage
    (the rule's name before its group: simulate, screen, rescreen, refine, ...)."""
    out: dict = {}
    for f in sorted(Path(folder).rglob("*.tsv")):
        lines = f.read_text().splitlines()
        if len(lines) < 2:
            continue
        s = float(lines[1].split("\t")[0])
        stage = f.stem.split("_")[0]
        out[stage] = out.get(stage, 0.0) + s
    return {"total": sum(out.values()), "by_stage": out}


def realisation_markdown(rec: dict) -> str:
    """The summary's section on the head rule's realisation: which one each calibrated reading of a
    cell run under both needs, per family and screening (from the record)."""
    rows = [(f["group"], k, v) for f in rec["families"] for k, v in sorted(f["realisation_needs"].items())]
    lines = ["", "## Which realisation of the head rule each calibrated coarse reading needs", "",
             "Cells run under both realisations "
             "(model.head_rule_realisation: the literal wall rule with slide_excess or slide_all "
             "at v_r dt >= 0.1 l_r).  A calibrated reading *needs* a realisation when its twin under the other one "
             "(every other choice the same, the same screening) does not calibrate.", "",
             "| family | screening | either | needs exact | needs single_correction |", "|---|---|---|---|---|"]
    lines += [f"| {g} | {int(k) + 1} | {v['either']} | {v['exact']} | {v['single_correction']} |" for g, k, v in rows]
    if not rows:
        lines.append("| none: no reading of a cell run under both realisations calibrates | | | | |")
    return "\n".join(lines) + "\n"


def compared(record: dict, reran: dict) -> dict:
    """What a check that reran ``reran`` (screen groups, the coarse-step scan, family scenarios) found equal to
    the record, as the record holds it: the rerun screens' digests, the coarse-step part's and each family
    scenario's metrics digests.  A verified entry carries it (replicate.records.verify), and is honoured only
    while the record still holds the same (:func:`_bound`)."""
    fam = (record.get("family_scenarios") or {}).get("scenarios", {})
    out = {"screen": {g: (record.get("screen_digests") or {}).get(g) for g in reran.get("screen", [])},
           "coarse_step": provenance.digest(record.get("coarse_step")) if reran.get("coarse_step") else None,
           "family_scenarios": {n: (fam.get(n) or {}).get("metrics_digest") for n in reran.get("family_scenarios", [])}}
    return json.loads(json.dumps(out))  # a copy: an entry shares no object with the record it describes


def verified_entry(record: dict, cfg: dict, commit: str, date: str, reran: dict, rebuilt: bool) -> dict:
    """A verified entry (written by replicate.records.verify only, after its reruns matched)."""
    return dict(fingerprints(cfg), commit=commit, date=date, reran=reran, record_rebuilt=rebuilt,
                compared=compared(record, reran))


def _bound(record: dict, v: dict) -> bool:
    """Whether a verified entry names what it compared and the record still holds exactly that."""
    return isinstance(v, dict) and "compared" in v and v["compared"] == compared(record, v.get("reran") or {})


def _verified(record: dict, part: str, now: dict) -> bool:
    return any(v.get(part) == now and _bound(record, v) for v in record.get("verified") or [])


def checked_by(record: dict, cfg: dict) -> dict:
    """For each part ("search", "build"), the verified entry that makes it fresh for this checkout, or
    None where its own fingerprints are this checkout's (what the article says of the record)."""
    now = fingerprints(cfg)
    return {part: next((v for v in reversed(record.get("verified") or [])
                        if v.get(part) == now[part] and _bound(record, v)), None)
            for part in ("search", "build")}


def stale_reasons(record: dict, cfg: dict) -> list[str]:
    """Why ``record`` no longer describes what this checkout would compute (empty: fresh).  Each
    part is fresh where its own fingerprints are this checkout's, or a verified entry's are."""
    if not record:
        return ["no record"]
    p = record.get("provenance", {})
    out = []
    if record.get("format") != FORMAT:
        out.append(f"record format {record.get('format')!r}, this code writes {FORMAT}")
    now = fingerprints(cfg)
    if not _verified(record, "search", now["search"]):
        out += _changes(p, now["search"], "the readings configuration changed", "the search's code changed")
    fam = record.get("family_scenarios")
    if fam and not _verified(record, "build", now["build"]):
        out += _changes(fam.get("provenance", {}), now["build"],
                        "the configuration changed since the family scenarios were built",
                        "the code changed since the family scenarios were built")
    return out


def _changes(recorded: dict, now: dict, config_changed: str, code_changed: str) -> list[str]:
    """Which of a part's two fingerprints (config_hash, sources_hash) differ from this checkout's, each
    said with both values."""
    return [f"{what} (record {recorded.get(key)}, now {now[key]})"
            for key, what in (("config_hash", config_changed), ("sources_hash", code_changed))
            if recorded.get(key) != now[key]]


#: what the record keeps of each claim of a family scenario's scorecard
CLAIM_FIELDS = ("class", "twin_of", "verdict", "value", "ci_low", "ci_high", "paper", "z", "n", "tolerance")


def scorecard_claims(path: Path) -> list[dict]:
    """The claims of a scorecard.csv as the record keeps them (the CSV's text fields)."""
    import csv

    with open(path, newline="") as fh:
        return [dict({"id": r["id"]}, **{k: r.get(k) for k in CLAIM_FIELDS}) for r in csv.DictReader(fh)]


def family_part(cfg: dict, results: Path, repo: Path | None = None) -> dict:
    """The family scenarios' part of the record, from their whole builds under ``results``
    (results/scenarios/<name>/: the scorecard and every figure target's metrics), with this
    checkout's build fingerprints: run it in the checkout the builds ran in.  Refuses a build whose
    metrics name another commit or a dirty tree."""

    rec = load(COMMITTED, sealed=False)
    reps = {family_scenarios.name(f["group"]): f for f in rec["families"] if f.get("representative")}
    out, commits = {}, set()
    for n in family_scenarios.declared(cfg):
        root = Path(results) / "scenarios" / n
        digests = {}
        for m in sorted((root / "metrics").glob("*.json")):
            data = json.loads(m.read_text())
            commits.add(data["git_commit"])
            digests[m.stem] = provenance.digest(data["metrics"])
        fam = reps[n]
        out[n] = {"group": fam["group"], "describe": fam["representative"]["describe"],
                  "calibration_claims": rec["search"]["calibration_claims"],
                  "metrics_digest": digests,
                  "claims": scorecard_claims(root / "scorecard.csv")}
    if len(commits) != 1 or any(c.endswith("-dirty") or c == "unknown" for c in commits):
        raise ValueError(f"the family builds under {results} ran at {sorted(commits)}: one clean commit needed")
    commit = commits.pop()
    return {"provenance": {"commit": commit,
                           "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                           "config_hash": build_config_hash(cfg), "sources_hash": build_sources_hash(repo),
                           "refresh": FAMILIES_REFRESH},
            "scenarios": out}


def load(path: Path | str | None = None, sealed: bool = True) -> dict | None:
    """The record at ``path`` (default the committed one), refused by name where damaged or edited by hand
    (replicate.records.sealing.load)."""
    return sealing.load(COMMITTED if path is None else path, sealed)


def write(record: dict, path: Path | str | None = None) -> Path:
    """Seal ``record`` and write it whole to ``path`` (default the committed one)."""
    return sealing.write(record, COMMITTED if path is None else path)


def build_check(root: Path | str | None) -> dict | None:
    """The build's own check of the committed record under ``root`` (rule record_check), None where there is
    none; refused (RecordError) where damaged or edited."""
    return sealing.load(Path(root) / CHECK) if root else None


def with_check(rec: dict, check: dict | None) -> dict:
    """``rec`` with the check's verified entry among its own, where the check found the rerun identical and was
    made of this very record (its seal): a copy, never written (the entry binds what it compared, as a committed
    one does, :func:`_bound`)."""
    if not check or check.get("status") != "identical" or not check.get("entry") or \
            check.get("record_seal") != (rec.get("seal") or {}).get("digest"):
        return rec
    out = json.loads(json.dumps(rec))
    out.setdefault("verified", []).append(check["entry"])
    return out


def choose(cfg: dict, root: Path | str | None) -> tuple[dict | None, str, list[str]]:
    """The record the article reads: the live one under ``root`` where built and fresh, else the
    committed one where fresh, by its own fingerprints, a committed verified entry or this build's own
    check (:data:`CHECK`).  Returns (record or None, where it came from, why the others were refused)."""
    refused = []
    for where, path in (("live search", Path(root) / LIVE if root else None), ("committed record", COMMITTED)):
        if path is None or not path.is_file():
            continue
        try:
            rec = load(path)
        except RecordError as err:
            refused.append(f"{where} refused: {err}")
            continue
        shown = path.relative_to(REPO) if path.is_relative_to(REPO) else path
        why = stale_reasons(rec, cfg)
        if not why:
            return rec, f"{where} ({shown})", refused
        if path == COMMITTED:
            try:
                check = build_check(root)
            except RecordError as err:
                check, why = None, why + [f"this build's check refused: {err}"]
            checked = with_check(rec, check)
            if checked is not rec and not stale_reasons(checked, cfg):
                made = Path(root) / CHECK
                made = made.relative_to(REPO) if made.is_relative_to(REPO) else made
                return checked, f"{where} ({shown}, checked by this build: {made})", refused
            if check:
                why = why + [f"this build's check ({CHECK}): {check.get('status')}: {check.get('why')}"
                             + "".join(f"; {p}" for p in check.get("problems") or [])]
        refused.append(f"{where} refused: " + "; ".join(why))
    return None, "", refused


def from_screening(cfg: dict, results: Path) -> dict:
    """A record of the screenings alone (the refinement not run or not finished): the same record
    with no refined evaluation, ``stages`` saying so; the held-out claims are then not evaluated, and
    the record says nothing of them (``nothing_reproduces`` is None).  Reads the final screens
    (after the top-up) where all exist, else the first screens, and says which."""
    folder = results / "readings" / "screen"
    final = sorted((folder / "final").glob("*.json"))
    first = sorted(folder.glob("*.json"))
    files, stage = (final, "screening (final, after the top-up)") if final and len(final) == len(first) else (
        first, "screening (first stage, before the top-up)")
    expected = len(readings.screening_groups(cfg))
    if len(files) != expected:
        raise ValueError(f"{folder}: {len(files)} screen files, the search has {expected}: not finished")
    screened = load_rows(files, Screened)
    rec = build(cfg, screened, [])
    rec["stages"] = [stage]
    rec["nothing_reproduces"] = None
    rec["search"]["screen_files"] = len(files)
    rec["search"]["job_s"] = job_seconds(results / "benchmarks" / "readings")
    scan = results / "readings" / "coarse_step.json"
    if scan.is_file():
        rec["coarse_step"] = coarse_step_summary(json.loads(scan.read_text()))
    return rec


def main(argv=None) -> int:
    try:
        return _main(argv)
    except RecordError as err:  # a damaged or hand-edited record: refused by name, not a traceback (issue 51)
        print(f"refused: {err}", file=sys.stderr)
        return 1


def _main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", default=str(REPO / "results"), help="results root of the finished search")
    ap.add_argument("--commit", action="store_true", help=f"copy the live record to {COMMITTED.relative_to(REPO)}")
    ap.add_argument("--screening-only", action="store_true",
                    help="write the live record from the screenings alone (the refinement not finished)")
    ap.add_argument("--searched-at", default="",
                    help="the commit the search's jobs ran at, where not this one (recorded as provenance.searched_at)")
    ap.add_argument("--families", action="store_true",
                    help="write <results>/readings/families.json from the family scenarios' builds under --results "
                         "(run it in the checkout they were built in); with --commit, into the record")
    ap.add_argument("--families-from", default="",
                    help="a families.json written by --families (in another worktree): with --commit, into the record")
    ap.add_argument("--coarse-step", action="store_true",
                    help="with --commit: replace the record's coarse-step part by <results>/readings/coarse_step.json "
                         "(the scan is independent of the screening; built at this commit, a clean tree)")
    ap.add_argument("--config", default=str(REPO / "config.yaml"))
    args = ap.parse_args(argv)
    cfg = checker.load(yaml.safe_load(Path(args.config).read_text()))
    live = Path(args.results) / LIVE
    if args.families or args.families_from:
        return _families_main(cfg, args)
    if args.coarse_step:
        return _coarse_step_main(cfg, args)
    if args.screening_only:
        rec = from_screening(cfg, Path(args.results))
        if args.searched_at:
            rec["provenance"]["searched_at"] = args.searched_at
        write(rec, live)
        print(f"wrote {live}: {rec['stages'][0]}, {rec['search']['screen_files']} screen files")
    committed = load(sealed=False)
    print("committed:", "fresh" if committed and not stale_reasons(committed, cfg) else
          "; ".join(stale_reasons(committed, cfg)))
    if not args.commit:
        return 0
    rec = load(live)
    why = stale_reasons(rec, cfg)
    if why:
        print(f"refused: {live} is not this checkout's search: " + "; ".join(why), file=sys.stderr)
        return 1
    write(rec)
    print(f"wrote {COMMITTED.relative_to(REPO)} from {live} (commit {rec['provenance']['commit']})")
    return 0


def _coarse_step_main(cfg: dict, args) -> int:
    """The record's coarse-step part from a scan built at this checkout's commit, its tree clean (the
    scan runs its own simulations: no screening file enters it).  The rest of the record is untouched;
    python -m replicate.records.verify then reruns the scan and the screening jobs it checks."""
    scan = json.loads((Path(args.results) / "readings" / "coarse_step.json").read_text())
    if scan["git_commit"] != provenance.git_commit() or scan["git_commit"].endswith("-dirty"):
        print(f"refused: the scan was built at {scan['git_commit']}, this checkout is {provenance.git_commit()} "
              "(build it here, on a clean tree: snakemake --cores 2 coarse_step)", file=sys.stderr)
        return 1
    if not args.commit:
        return 0
    rec = load(sealed=False)
    rec["coarse_step"] = coarse_step_summary(scan)
    write(rec)
    print(f"wrote {COMMITTED.relative_to(REPO)}: the coarse-step scan of {scan['git_commit'][:7]}")
    return 0


def _families_main(cfg: dict, args) -> int:
    if args.families:
        part = family_part(cfg, Path(args.results))
        path = Path(args.results) / "readings" / "families.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(part, indent=1, sort_keys=True) + "\n")
        print(f"wrote {path}: {len(part['scenarios'])} family scenarios built at {part['provenance']['commit'][:7]}")
    else:
        path = Path(args.families_from)
        part = json.loads(path.read_text())
    if not args.commit:
        return 0
    rec = load(sealed=False)
    rec["family_scenarios"] = part
    write(rec)
    print(f"wrote {COMMITTED.relative_to(REPO)}: family scenarios from {path}")
    why = stale_reasons(rec, cfg)
    if why:
        print("the record is not fresh for this checkout: " + "; ".join(why) + " (python -m replicate.records.verify)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
