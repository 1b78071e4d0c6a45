"""Cluster resources per rule, sized from what the rules measured (their ``benchmark:`` files).

``python -m replicate.dev.resources [results/benchmarks]`` reads every benchmark TSV of a full build
(Snakemake writes wall seconds ``s`` and peak resident memory ``max_rss`` in MB), groups them by
rule and prints the ``set-resources`` block of ``profiles/slurm/config.yaml``:

* ``runtime`` (minutes) = max(MIN_RUNTIME_MIN, ceil(RUNTIME_FACTOR x the longest job / 60));
* ``mem_mb`` = max(MIN_MEM_MB, MEM_FACTOR x the largest peak, rounded up to 256 MB);
* ``cpus_per_task`` = 1: every job is one process on one core (numba kernels without threads,
  ffmpeg with ``-threads 1``).

The factors are margins for a slower cluster node and a bigger config: a user whose overrides run
longer (more rods, a finer sweep) scales ``runtime`` with the simulated rod-time.  Rules whose name
is generated per variant (``simulate_batch_<variant>``, ``sensitivity_<batch>``) are sized by their
family, the largest member.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

RUNTIME_FACTOR = 4.0   # margin on the longest measured job
MIN_RUNTIME_MIN = 5    # minutes: a scheduler's usual granularity, and room for a slow start
MEM_FACTOR = 2.0       # margin on the peak resident memory
MIN_MEM_MB = 1024

#: benchmark folder (or file stem) -> rule (or rule family) it measures
#: the readings search's benchmark files (results/benchmarks/readings/<stage>_*.tsv) -> their rule
READINGS_RULES = {"simulate": "readings_simulate", "screen": "readings_screen", "rescreen": "readings_rescreen",
                  "refine": "readings_refine", "summary": "readings"}
FAMILIES = {
    "simulate": "simulate_rod",
    "analyse": "analyse_experiment",
    "measure": "measure_target",
    "plot": "plot_target",
    "report": "report_section",
    "movies": "render_movies",
    "readings": "readings",
    "sensitivity": "sensitivity_*",
    "sensitivity_summary": "sensitivity",
    "sensitivity_dt": "sensitivity_dt",
    "compile_kernels": "compile_kernels",
    "scorecard": "scorecard_table",
}


def read(root) -> dict[str, list[tuple[str, float, float]]]:
    """rule -> [(benchmark file, seconds, max_rss MB)] for every TSV under ``root``."""
    out: dict[str, list] = {}
    root = Path(root)
    for f in sorted(root.rglob("*.tsv")):
        rel = f.relative_to(root).parts
        head, row = f.read_text().splitlines()[:2]
        cols = dict(zip(head.split("\t"), row.split("\t")))
        key = rel[0] if len(rel) > 1 else f.stem
        rule = FAMILIES.get(key, key)
        if key == "simulate" and rel[-1].startswith("batch_"):
            rule = "simulate_batch_*"
        if key == "report" and rel[-1] == "index.tsv":
            rule = "report_index"
        if key == "readings":  # the search's rules and the coarse-step scan share a folder: by file name
            rule = READINGS_RULES.get(f.stem.split("_")[0].rstrip("0123456789"), "readings")
            rule = {"coarse_step": "coarse_step", "record_check": "record_check"}.get(f.stem, rule)
        rss = float(cols["max_rss"]) if cols.get("max_rss", "-") not in ("-", "NA", "") else 0.0
        out.setdefault(rule, []).append((str(f.relative_to(root)), float(cols["s"]), rss))
    return out


def size(jobs: list[tuple[str, float, float]]) -> dict:
    s = max(j[1] for j in jobs)
    rss = max(j[2] for j in jobs)
    return {"runtime": max(MIN_RUNTIME_MIN, math.ceil(RUNTIME_FACTOR * s / 60.0)),
            "mem_mb": max(MIN_MEM_MB, 256 * math.ceil(MEM_FACTOR * rss / 256.0)), "cpus_per_task": 1}


def sized(root) -> dict[str, dict]:
    return {rule: size(jobs) for rule, jobs in sorted(read(root).items())}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m replicate.dev.resources",
                                 description="The Slurm resources each rule needs, sized from Snakemake's benchmark "
                                             "files (runtime and memory per rule: profiles/slurm/config.yaml).")
    ap.add_argument("folder", nargs="?", default="results/benchmarks", help="the benchmark files' folder")
    root = ap.parse_args(sys.argv[1:] if argv is None else argv).folder  # an unknown flag: usage, exit 2
    measured = read(root)
    if not measured:
        print(f"no benchmark files under {root}: build first (snakemake --cores 2 all_figures)", file=sys.stderr)
        return 1
    print(
        f"# sized by `python -m replicate.dev.resources {root}`: "
        f"runtime = max({MIN_RUNTIME_MIN}, ceil({RUNTIME_FACTOR:g} x longest job / 60)) min, "
        f"mem_mb = max({MIN_MEM_MB}, {MEM_FACTOR:g} x peak RSS)"
    )
    for rule, jobs in sorted(measured.items()):
        r = size(jobs)
        longest = max(jobs, key=lambda j: j[1])
        print(f"  {rule}: {{runtime: {r['runtime']}, mem_mb: {r['mem_mb']}, cpus_per_task: 1}}   # {len(jobs)} jobs, "
              f"longest {longest[1]:.1f} s, peak {max(j[2] for j in jobs):.0f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
