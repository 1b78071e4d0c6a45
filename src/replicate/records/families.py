"""One scenario per family of calibrated readings: the family's representative as
a protocol that builds every figure, so that its scorecard column is a whole build and not the
search's small runs.

The representative is chosen by :func:`replicate.records.record.representative`, a rule fixed
before looking at the results: among the family's readings calibrated in *every* screening, the one
whose worst calibration sum of z^2 over the screenings is lowest (ties broken by the reading key).
A family with no reading calibrated in every screening has no scenario.

A reading fixes the time step and the sampling interval.  A whole build at a coarse step needs every
run's frames and lengths to be whole steps, and the sampling interval a whole number of frames
(replicate.config's checks), so :func:`protocol` also sets, for every named experiment and figure
target whose ``record_interval_s`` would break that, the frames the search itself used for its runs
(:func:`replicate.readings.design.record_interval`, kept where the sampling interval is a whole
number of them, else every step), and rounds each run length up to whole frames
(:func:`~replicate.readings.design.whole_frames`); fig4d's noise-free run, drawn at
``FRAMES_DRAWN`` frames, lasts the shortest whole number of such frames of steps at or above its
config.yaml length.  Nothing else of config.yaml changes: the D_l
runs keep its length bounds and D_t rule (the screening has no D_l run).

The protocol files are ``protocols/families/<name>.yaml``, written from the committed record by
``python -m replicate.records.families --write`` and declared under ``scenarios:`` in config.yaml;
``tests/test_readings_record.py`` checks that they are what the record's representatives give.
They are built whole, too long for ``all_figures`` (13 builds), by one command::

    python -m replicate.records.families --build --cores 2 && python -m replicate.records.record --families --commit

(each scenario's figures too, reusing all of it: ``snakemake all_figures --config scenario=<name>``).
"""
from __future__ import annotations

import argparse
import copy
import json
import math
from pathlib import Path

import yaml

from .. import checker
from ..base import ROOT, multiple
from ..figures.fig4d import FRAMES_DRAWN
from ..readings.design import record_interval, whole_frames

FOLDER = ROOT / "protocols" / "families"
#: the committed record the protocols are written from (replicate.records.record.COMMITTED)
RECORD = ROOT / "workflow" / "records" / "readings.json"


def name(group: str) -> str:
    """``family_<step>_<sampling>_<end of stay>`` from the family's label, e.g. "coarse step, coarser
    sampling, any exit" -> ``family_coarse_coarser_any``."""
    return "family_" + "_".join(part.split()[0].split("-")[0] for part in group.split(", "))


def _frames(rec: float, dt: float, si: float, frames_s: float) -> float | None:
    """The frames a run recorded every ``rec`` s gets under step ``dt`` and sampling ``si`` (None: keep)."""
    if multiple(rec, dt) and multiple(si, rec):
        return None
    for cand in (record_interval(dt, frames_s), dt):
        if multiple(si, cand):
            return cand
    raise ValueError(f"sampling interval {si} s is not a whole number of steps of {dt} s")


def _timing(section: dict, dt: float, si: float, frames_s: float, parent: float | None = None) -> dict:
    """The overrides of one experiment or target (nested dicts walked, each under its own frames or
    its parent's) that make its frames whole steps dividing the sampling interval, a movie's frames
    whole steps, and every length (a key ending in ``duration_s``) whole frames."""
    out: dict = {}
    rec = section.get("record_interval_s")
    new = _frames(rec, dt, si, frames_s) if isinstance(rec, (int, float)) else None
    if new is not None:
        out["record_interval_s"] = round(new, 9)
    step = new if new is not None else rec if isinstance(rec, (int, float)) else parent
    fi = section.get("frame_interval_s")  # a movie's frames: whole steps (no analysis samples them)
    if isinstance(fi, (int, float)) and not multiple(fi, dt):
        out["frame_interval_s"] = round(record_interval(dt, fi), 9)
    for k, v in section.items():
        if k.endswith("duration_s") and isinstance(v, (int, float)) and step and not multiple(v, step):
            out[k] = round(whole_frames(v, step), 9)
        elif k.endswith("duration_s") and isinstance(v, list) and step and not all(multiple(x, step) for x in v):
            out[k] = [round(whole_frames(x, step), 9) for x in v]
        elif isinstance(v, dict):
            sub = _timing(v, dt, si, frames_s, step)
            if sub:
                out[k] = sub
    return out


def protocol(cfg: dict, rep: dict) -> dict:
    """The scenario overlay of a family's representative (the record's ``representative`` entry):
    its model and analysis choices, and the frames a whole build at its step needs."""
    over = copy.deepcopy(rep["protocol"])
    dt, si = over["model"]["dt_s"], over["analysis"]["sample_interval_s"]
    frames_s = cfg["readings"]["runs"]["frames_s"]
    for section in ("experiments", "targets"):
        fixes = {k: t for k, v in cfg[section].items()
                 if isinstance(v, dict) and not isinstance(v.get("dt_s"), list) and (t := _timing(v, dt, si, frames_s))}
        if fixes:
            over[section] = fixes
    # corner_escapes is a time-step study of its own (its dt_s list keeps its frames), but its
    # default-D_t run is at the reading's step, recorded at corner_angle.vertex's frames
    esc, vertex = cfg["targets"].get("corner_escapes"), cfg["targets"].get("corner_angle", {}).get("vertex")
    if esc and vertex:
        rec = over.get("targets", {}).get("corner_angle", {}).get("vertex", {}).get("record_interval_s",
                                                                                   vertex["record_interval_s"])
        if not multiple(esc["default_Dt_duration_s"], rec):
            over.setdefault("targets", {}).setdefault("corner_escapes", {})["default_Dt_duration_s"] = round(
                whole_frames(esc["default_Dt_duration_s"], rec), 9)
    fig4d = cfg["targets"].get("fig4d")
    if fig4d and not multiple(fig4d["duration_s"] / FRAMES_DRAWN, dt):  # the noise-free run: FRAMES_DRAWN frames
        whole = FRAMES_DRAWN * dt * math.ceil(fig4d["duration_s"] / (FRAMES_DRAWN * dt) - 1e-9)
        over.setdefault("targets", {}).setdefault("fig4d", {})["duration_s"] = round(whole, 9)
    return over


def header(group: str, rep: dict, record: dict) -> str:
    p = record["provenance"]
    return "\n".join([
        f"# Scenario {name(group)}: the representative of the readings family \"{group}\"",
        "# (replicate.records.families; written from workflow/records/readings.json,",
        f"# searched at {p.get('searched_at')}, recorded at {p['commit'][:7]}).  Rule fixed before looking: among the",
        "# family's readings calibrated in every screening, the lowest worst calibration sum of z^2; its calibration",
        "# claims are not evidence, every other claim of its scorecard is held out.",
        "# Regenerate: python -m replicate.records.families --write",
        f"# Reading: {rep['describe']}",
        "",
    ])


def expected(cfg: dict, record: dict) -> dict:
    """name -> (group, overlay) of every family with a representative in ``record``."""
    return {name(f["group"]): (f["group"], protocol(cfg, f["representative"]))
            for f in record["families"] if f.get("representative")}


def declared(cfg: dict) -> list[str]:
    """The family scenarios config.yaml declares (their protocol files under protocols/families/)."""
    return [n for n, p in (cfg.get("scenarios") or {}).items() if Path(p).parent == FOLDER.relative_to(ROOT)]


def build(names: list[str], cores: int) -> int:
    """Build each family scenario whole, one Snakemake run per scenario as the active root (its
    small runs batched as results/'s are: ~40 jobs each, where one run of all of them as side
    roots would start ~2400), every figure target's metrics and the scorecard."""
    import subprocess

    failed = []
    for n in names:
        cmd = ["snakemake", "--cores", str(cores), "scorecard", "--config", f"scenario={n}", "--quiet", "rules"]
        print("+", " ".join(cmd), flush=True)
        if subprocess.call(cmd, cwd=ROOT):
            failed.append(n)
    if failed:
        print(f"failed: {', '.join(failed)}", flush=True)
    return 1 if failed else 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--write", action="store_true", help=f"write {FOLDER.relative_to(ROOT)}/<name>.yaml")
    ap.add_argument("--build", action="store_true", help="build every declared family scenario's scorecard")
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args(argv)
    cfg = checker.load(yaml.safe_load((ROOT / "config.yaml").read_text()))
    rec = json.loads(RECORD.read_text())
    reps = {f["group"]: f["representative"] for f in rec["families"] if f.get("representative")}
    for n, (group, over) in expected(cfg, rec).items():
        path = FOLDER / f"{n}.yaml"
        print(f"{n}: {reps[group]['describe']}")
        if args.write:
            FOLDER.mkdir(parents=True, exist_ok=True)
            path.write_text(header(group, reps[group], rec) + yaml.safe_dump(over, sort_keys=True))
    return build(declared(cfg), args.cores) if args.build else 0


if __name__ == "__main__":
    raise SystemExit(main())
