"""Check that a change left the readings record's numbers where they were, without rerunning the
whole search (three hours on two cores), and say so in the record.

``python -m replicate.records.verify`` (on a committed checkout) makes a clean git worktree at HEAD
in a temporary folder and reruns there, from nothing (no shared cache), a fixed part of what the
record holds:

- the screening jobs :data:`GROUPS` (screening 1 at dt 4 s, 1 s and 0.5 s: the coarse steps where the
  head rule's realisation is a dimension, and a moderate one; their cells' simulations too), each
  output compared byte for byte with the record's digest of the search's own file;
- the coarse-step scan (target ``coarse_step``): every number the record keeps of it, exactly;
- the family scenario :data:`FAMILY`, built whole (every figure target's metrics): each target's
  metrics digest against the record's.

Where ``--search-results`` names the search's own results folder (its 24 screen files), the record
is also rebuilt from them by this checkout's code and compared with the committed one, and, for a
record without screen digests, they are added from those files.

Only where everything rerun is identical does it append to the record's ``verified`` list an entry
with this checkout's fingerprints (replicate.records.record.fingerprints), the commit, the date and
what was rerun; stale_reasons then accepts the record for this checkout.  Anything else exits 1 with
the differences: the change moved the numbers, and the record must be refreshed in full.  What was
not rerun (the other screening jobs and family scenarios) is not checked: the entry lists what was.
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from .. import checker, provenance
from . import record, sealing

#: the screening jobs rerun (readings.screening.group_name): ~6 min of job time on two cores
GROUPS = ("s0-dt4", "s0-dt1", "s0-dt0.5")
#: the family scenario rebuilt whole: the coarsest step's (about a minute)
FAMILY = "family_coarse_coarser_any"
#: the parts of the record a rebuild from the same screen files must leave as they are
CONTENT = ("format", "stages", "search", "families", "heldout", "nothing_reproduces", "best_by_calibration")


def _clean(repo: Path) -> str:
    out = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=repo, capture_output=True,
                         text=True, check=True).stdout
    return out.strip()


def _head(commit: str | None = None) -> str:
    """The commit (``commit``, default this checkout's HEAD) without git_commit's "-dirty": a test or a document
    edited while the reruns ran changes no fingerprint, and the fingerprints are compared beside it."""
    return (provenance.git_commit() if commit is None else commit).removesuffix("-dirty")


def _snakemake(wt: Path, cores: int, *args: str) -> None:
    env = dict(os.environ, PYTHONPATH=str(wt / "src"))
    cmd = [str(Path(sys.executable).with_name("snakemake")), "--cores", str(cores), *args, "--quiet", "rules"]
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, cwd=wt, env=env, check=True)


def rerun(wt: Path, cores: int, groups: tuple[str, ...], family: str) -> None:
    """Build, in the worktree ``wt``, the screen files of ``groups``, the coarse-step scan and the
    family scenario's scorecard."""
    _snakemake(wt, cores, *[f"results/readings/screen/{g}.json" for g in groups], "results/readings/coarse_step.json")
    _snakemake(wt, cores, "scorecard", "--config", f"scenario={family}")


def compare(rec: dict, wt: Path, groups: tuple[str, ...], family: str) -> list[str]:
    """What differs between the rerun outputs under ``wt/results`` and the record (empty: identical)."""
    res = wt / "results"
    out = []
    digests = rec.get("screen_digests") or {}
    for g in groups:
        got = record.file_digest(res / "readings" / "screen" / f"{g}.json")
        if digests.get(g) != got:
            out.append(f"screen {g}: record {digests.get(g)}, rerun {got}")
    scan = record.coarse_step_summary(json.loads((res / "readings" / "coarse_step.json").read_text()))
    kept = rec.get("coarse_step", {})
    for k in ("readings", "dts", "Pe", "bands", "window", "metrics"):
        if kept.get(k) != json.loads(json.dumps(scan[k])):
            out.append(f"coarse_step.{k} differs")
    kept = rec.get("family_scenarios", {}).get("scenarios", {}).get(family, {})
    want = kept.get("metrics_digest")
    got = {m.stem: provenance.digest(json.loads(m.read_text())["metrics"])
           for m in sorted((res / "scenarios" / family / "metrics").glob("*.json"))}
    if want != got:
        diff = sorted(k for k in set(want or {}) | set(got) if (want or {}).get(k) != got.get(k))
        out.append(f"family scenario {family}: metrics differ for {diff}")
    card = res / "scenarios" / family / "scorecard.csv"
    if card.is_file() and kept.get("claims") != record.scorecard_claims(card):
        out.append(f"family scenario {family}: its scorecard's claims differ (the verdict rule changed?)")
    return out


def _content(rec: dict, key: str):
    """The record's ``key`` as compared on a rebuild: the search's job seconds (``search.job_s``, a
    timing of the machine the search ran on, not a number of the search) left out."""
    v = json.loads(json.dumps(rec.get(key)))
    if key == "search" and isinstance(v, dict):
        v.pop("job_s", None)
    return v


def rebuild(rec: dict, cfg: dict, search_results: Path) -> tuple[dict, list[str]]:
    """The screen digests of the search's own files and what differs between the record rebuilt
    from them by this code and the committed one (:func:`_content`)."""
    folder = search_results / "readings" / "screen"
    digests = {f.stem: record.file_digest(f) for f in sorted(folder.glob("*.json"))}
    again = record.from_screening(cfg, search_results)
    diff = [k for k in CONTENT if _content(again, k) != _content(rec, k)]
    return digests, diff


def rerun_and_compare(repo: Path, rec: dict, cores: int, keep: bool = False) -> list[str]:
    """Rerun :data:`GROUPS`, the coarse-step scan and :data:`FAMILY` from nothing in a clean git worktree at
    HEAD in a temporary folder (removed after, also on SIGTERM, unless ``keep``) and say what differs from
    ``rec`` (empty: identical)."""
    wt = Path(tempfile.mkdtemp(prefix="verify-")) / "wt"
    subprocess.run(["git", "worktree", "add", "-q", "--detach", str(wt), "HEAD"], cwd=repo, check=True)

    def _stop(signum, frame):  # SIGTERM: unwind through the finally below, which removes the worktree
        raise SystemExit(128 + signum)

    old_term = signal.signal(signal.SIGTERM, _stop)
    try:
        rerun(wt, cores, GROUPS, FAMILY)
        return compare(rec, wt, GROUPS, FAMILY)
    finally:
        signal.signal(signal.SIGTERM, old_term)
        if not keep:
            subprocess.run(["git", "worktree", "remove", "--force", str(wt)], cwd=repo, check=False)


#: what the build's own check (rule record_check) found: ``identical`` is the only status that makes the
#: committed record fresh for the checkout it checked (replicate.records.record.choose)
CHECK_STATUSES = ("not needed", "identical", "differs", "not checked")


def check(cfg: dict, out: Path | str, cores: int = 2) -> dict:
    """The build's own check of the committed record (rule ``record_check``, issue 50): no hand step for a
    change that keeps every number.  Where the record is stale for this checkout only because the code or
    config.yaml changed, rerun what :func:`main` reruns and, where identical, write ``out`` (sealed) holding the
    verified entry :func:`main` would commit, marked ``automatic``; the article and
    tests/test_readings_record.py then take the committed record for this checkout
    (replicate.records.record.choose), nothing is committed.  Not checked, quickly: a build under another
    configuration than config.yaml's (the record holds config.yaml's numbers), uncommitted changes (the rerun
    is of the commit), or no readable record.  ``out`` always names its status and why."""
    repo = record.REPO

    def done(status: str, why: str, problems: list[str] | None = None, entry: dict | None = None) -> dict:
        result = {"status": status, "why": why, "problems": problems or [], "entry": entry,
                  "record_seal": (rec.get("seal") or {}).get("digest") if rec else None,
                  "fingerprints": record.fingerprints(cfg)}
        sealing.write(result, out)
        print(f"record_check: {status}: {why}" + "".join(f"\n  {p}" for p in problems or []), flush=True)
        return result

    rec = None
    try:
        rec = record.load()
    except record.RecordError as err:
        return done("not checked", f"the committed record is refused: {err}")
    if rec is None:
        return done("not checked", f"no record at {record.COMMITTED}")
    if not record.stale_reasons(rec, cfg):
        return done("not needed", "the committed record's fingerprints, or a verified entry's, are this checkout's")
    base = checker.load(yaml.safe_load((repo / "config.yaml").read_text()))
    if record.build_config_hash(cfg) != record.build_config_hash(base):
        return done("not checked", "this build's configuration is not config.yaml's, and the record holds "
                                   "config.yaml's numbers")
    changed = record.uncommitted(repo)
    if changed:
        return done("not checked", f"uncommitted changes to {', '.join(changed[:5])}"
                                   f"{' and more' if len(changed) > 5 else ''}, and the check reruns the commit: "
                                   "commit them and build again")
    commit, before = provenance.git_commit(), record.fingerprints(cfg)
    problems = rerun_and_compare(repo, rec, cores)
    if record.fingerprints(cfg) != before or _head() != _head(commit):
        return done("not checked", f"the checkout changed while the check reran {commit[:7]}: build again")
    if problems:
        return done("differs", f"the change moved the record's numbers: refresh it in full ({record.REFRESH})",
                    problems)
    entry = record.verified_entry(rec, cfg, commit,
                                  datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                                  {"screen": list(GROUPS), "coarse_step": True, "family_scenarios": [FAMILY]},
                                  False)
    entry["automatic"] = True
    return done("identical", f"reran {', '.join(GROUPS)}, coarse_step and {FAMILY} at {commit[:7]}: identical",
                entry=entry)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--search-results", default="",
                    help="the search's own results folder: rebuild the record from its screen files and compare")
    ap.add_argument("--keep", action="store_true", help="keep the worktree (its path is printed)")
    args = ap.parse_args(argv)
    repo = record.REPO
    if _clean(repo):
        print("refused: the checkout has uncommitted changes; commit them first (the entry names a commit)",
              file=sys.stderr)
        return 1
    cfg = checker.load(yaml.safe_load((repo / "config.yaml").read_text()))
    try:
        rec = record.load(sealed=False)  # a format-1 record (before the seal) is sealed on writing
    except record.RecordError as err:
        print(f"refused: {err}", file=sys.stderr)
        return 1
    if rec is None:
        print(f"refused: no record at {record.COMMITTED}", file=sys.stderr)
        return 1
    rebuilt, problems = False, []
    if args.search_results:
        folder = Path(args.search_results) / "readings" / "screen"
        if not folder.is_dir():
            print(f"refused: --search-results {args.search_results}: no folder {folder} (the search's own results "
                  "folder holds readings/screen/*.json)", file=sys.stderr)
            return 1
        try:
            digests, diff = rebuild(rec, cfg, Path(args.search_results))
        except ValueError as err:
            print(f"refused: --search-results {args.search_results}: {err}", file=sys.stderr)
            return 1
        if rec.get("screen_digests") not in (None, digests):
            problems.append("the search results named are not the record's (screen digests differ)")
        problems += [f"record rebuilt from the search's files: {k} differs" for k in diff]
        if problems:  # before the reruns: nothing to gain from minutes of jobs (issue 51)
            print("refused before any rerun:\n  " + "\n  ".join(problems), file=sys.stderr)
            return 1
        rec.setdefault("screen_digests", digests)
        rebuilt = True
    commit, before = provenance.git_commit(), record.fingerprints(cfg)
    problems += rerun_and_compare(repo, rec, args.cores, args.keep)
    if record.fingerprints(cfg) != before or _head() != _head(commit):
        print(f"not verified: the checkout changed while the check reran {commit[:7]}; run it again", file=sys.stderr)
        return 1
    if problems:
        print(f"not verified: the change moved the record's numbers (refresh it in full: {record.REFRESH}):\n  "
              + "\n  ".join(problems), file=sys.stderr)
        return 1
    entry = record.verified_entry(rec, cfg, commit,
                                  datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                                  {"screen": list(GROUPS), "coarse_step": True, "family_scenarios": [FAMILY]},
                                  rebuilt)
    rec.setdefault("verified", []).append(entry)
    record.write(rec)
    print(f"verified at {commit[:7]}: reran {', '.join(GROUPS)}, coarse_step, {FAMILY}: identical; "
          f"record rebuilt from the search's files: {rebuilt}.  Wrote {record.COMMITTED.relative_to(repo)}: commit it.")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
