"""Speed benchmark of the SPR lane kernel: ``python -m replicate.dev.bench``.

Runs the 40 mm square at Pe = 13 with the workflow's recording interval and lane
count (16 rods per kernel call, as the Pe = 13 runs of config.yaml) and compares the
kernel's cost per rod-step with the cost of drawing the same random numbers (3
standard normals per try; 4 with length fluctuations) from the same kind of
Generator in the same process.  Two RNG costs are measured: NumPy's vectorised
``Generator.standard_normal(out=...)`` into a reused buffer, and scalar draws from the
Generator inside a numba loop (what the kernel does); the ratio uses the cheaper of
the two, so it is the honest overhead of the physics over the noise.

Before the last line: ns per free step (the same rods in a 4 m square, where no step
meets a wall) and ns per wall step (the rest of the Pe = 13 run's time divided by its
wall steps: head-rule steps plus redrawn tries), for 1, 8, 16, 64 and 256 lanes; and the
cost of the kernel's fast head-rule route alone (:func:`fast_route_ns`).
Each of those figures is the best of ``--repeats`` runs (this is a shared machine: the spread
between runs is often 20 %).  The last line is the interleaved measurement (:func:`interleaved`: kernel and
draws timed in turn ``--interleaved`` times, medians, spread, the ratio of the medians), machine-readable:

    bench: kernel_ns_per_step=<median> rng_ns_per_step=<median> ratio=<of the medians> steps_per_s=<z>
    repeats=<n> kernel_spread=<max/min - 1> draws_spread=<max/min - 1>
"""
from __future__ import annotations

import argparse
import time

import numpy as np
from numba import njit

from .. import dynamics, geometry
from ..base import ROOT


@njit(cache=True)
def _draw_scalar(rng, n):
    acc = 0.0
    for _ in range(n):
        acc += rng.standard_normal()
    return acc


def rng_cost_ns(n_numbers: int, seed: int = 1) -> tuple[float, float]:
    """ns per standard normal: (numpy vectorised into a reused buffer, numba scalar draws)."""
    rng = np.random.default_rng(seed)
    buf = np.empty(1 << 16)
    reps = max(1, n_numbers // buf.size)
    rng.standard_normal(out=buf)
    t0 = time.perf_counter()
    for _ in range(reps):
        rng.standard_normal(out=buf)
    vec = (time.perf_counter() - t0) / (reps * buf.size) * 1e9
    _draw_scalar(rng, 10)
    t0 = time.perf_counter()
    _draw_scalar(rng, n_numbers)
    scal = (time.perf_counter() - t0) / n_numbers * 1e9
    return vec, scal


def _best_run(chamber, model, duration, lanes, record, repeats):
    best, run = np.inf, None
    for r in range(repeats):
        rng = np.random.default_rng(r)
        t0 = time.perf_counter()
        run = dynamics.simulate_lanes(chamber, model, duration, rng, lanes, record_interval=record)
        best = min(best, time.perf_counter() - t0)
    return best, run.counter_totals()


def interleaved(chamber, model, duration, lanes, record, repeats: int) -> dict:
    """The kernel's ns per rod-step and its random draws' ns per rod-step, timed in turn ``repeats`` times (kernel,
    then the draws of that run's normals, then the kernel again ...), so that a change of the machine's state
    (another process, the clock, placement) falls on both alike (issue 53: single ratios ranged 1.38-2.27).
    Returns each series, their medians, their spread (max/min - 1) and the ratio of the medians; the draws are
    the cheaper of NumPy's vectorised and numba's scalar standard normals (:func:`rng_cost_ns`)."""
    kernel, draws = [], []
    for r in range(repeats):
        rng = np.random.default_rng(r)
        t0 = time.perf_counter()
        run = dynamics.simulate_lanes(chamber, model, duration, rng, lanes, record_interval=record)
        dt = time.perf_counter() - t0
        c = run.counter_totals()
        per_try = 4 if model.D_l > 0 else 3
        tries = c["steps"] + c["tail_rejections"]
        vec, scal = rng_cost_ns(per_try * tries, seed=r)
        kernel.append(dt / c["steps"] * 1e9)
        draws.append(min(vec, scal) * per_try * tries / c["steps"])
    med_k, med_d = float(np.median(kernel)), float(np.median(draws))
    return {"kernel_ns": kernel, "draws_ns": draws, "kernel_median": med_k, "draws_median": med_d,
            "kernel_spread": max(kernel) / min(kernel) - 1.0, "draws_spread": max(draws) / min(draws) - 1.0,
            "ratio_of_medians": med_k / med_d, "ratios": [k / d for k, d in zip(kernel, draws)]}


def _fast_route_runner(borrow: bool, literal4: bool):
    # not cached: the three closures share one qualified name and source line, numba's cache key
    @njit(cache=False)
    def run(reps, x, y, th, c, s, x1, y1, th1, c1, s1, l, walls, radius, kind):
        w = dynamics.lanes.borrowed(walls) if borrow else walls
        nw = walls.shape[0]
        acc = 0.0
        for _ in range(reps):
            for i in range(x.shape[0]):
                if literal4:
                    ok, x2, y2, th2, c2, s2 = dynamics.lanes.fast_lane(
                        x[i],
                        y[i],
                        th[i],
                        l,
                        c[i],
                        s[i],
                        x1[i],
                        y1[i],
                        th1[i],
                        l,
                        c1[i],
                        s1[i],
                        0,
                        False,  # zero_normal
                        False,  # per_wall
                        False,  # single (head_rule_realisation)
                        kind,
                        w,
                        radius,
                        4,
                    )
                else:
                    ok, x2, y2, th2, c2, s2 = dynamics.lanes.fast_lane(
                        x[i],
                        y[i],
                        th[i],
                        l,
                        c[i],
                        s[i],
                        x1[i],
                        y1[i],
                        th1[i],
                        l,
                        c1[i],
                        s1[i],
                        0,
                        False,  # zero_normal
                        False,  # per_wall
                        False,  # single (head_rule_realisation)
                        kind,
                        w,
                        radius,
                        nw,
                    )
                acc += x2 + y2 + c2 + ok
        return acc
    return run


_FAST_ROUTE_RUNNERS = {"walls array, run-time wall count": _fast_route_runner(False, False),
                       "borrowed view, run-time wall count": _fast_route_runner(True, False),
                       "borrowed view, literal 4 (the kernel's square)": _fast_route_runner(True, True)}


def fast_route_ns(n: int = 4096, reps: int = 200, repeats: int = 5) -> dict:
    """ns per call of the kernel's fast head-rule route (``dynamics.lanes.fast_lane``: the head test and the
    slide_excess correction and checks) in isolation, at full throughput: n independent rods of 15 mm
    in the 40 mm square [0, 40]^2 whose free proposals put the head 1e-6 to 0.01 mm beyond the right
    wall (every call takes the route and accepts).  Three ways of calling it: with the walls array
    (numba increfs and decrefs it around each call: two atomic operations), through the kernel's
    borrowed view (``dynamics.lanes.borrowed``), and with the wall count a literal 4 (the kernel's square:
    LLVM unrolls the wall loops).  Best of ``repeats``."""
    ch = geometry.square(40.0)
    kind, walls, radius, _ = ch.kernel_args()
    rng = np.random.default_rng(1)
    l = 15.0
    th = rng.uniform(-1.2, 1.2, n)
    c, s = np.cos(th), np.sin(th)
    y = rng.uniform(10.0, 30.0, n)
    x = 40.0 - 0.5 * l * c - rng.uniform(0.0, 0.01, n)
    th1 = th + 0.0094 * rng.standard_normal(n)  # rotational noise of Pe = 13, dt = 0.005 s
    c1, s1 = np.cos(th1), np.sin(th1)
    y1 = y + 0.0087 * s + 0.02 * rng.standard_normal(n)
    x1 = 40.0 + rng.uniform(1e-6, 0.01, n) - 0.5 * l * c1  # the head beyond x = 40
    out = {}
    for name, run in _FAST_ROUTE_RUNNERS.items():
        run(1, x, y, th, c, s, x1, y1, th1, c1, s1, l, walls, radius, kind)
        best = np.inf
        for _ in range(repeats):
            t0 = time.perf_counter()
            run(reps, x, y, th, c, s, x1, y1, th1, c1, s1, l, walls, radius, kind)
            best = min(best, time.perf_counter() - t0)
        out[name] = best / (reps * n) * 1e9
    return out


#: a benchmark file's rule, by its path under results/benchmarks/ (first folder, or the file's stem)
RULE_GROUPS = {
    "simulate": "simulation",
    "sensitivity": "sensitivity points",
    "measure": "measure_target",
    "plot": "plot_target",
    "movies": "render_movies",
    "analyse": "analyse_experiment, analyse_batch_*",
    "report": "report_section, report_index",
    "sensitivity_summary": "sensitivity (summary and figures)",
    "sensitivity_dt": "sensitivity (summary and figures)",
    "compile_kernels": "compile_kernels",
    "scorecard": "scorecard",
    "readings": "readings",
}


def _job_seconds(tsv) -> float:
    return float(tsv.read_text().splitlines()[1].split("\t")[0])


def workflow_time(results="results") -> dict:
    """Time of a workflow run from its benchmark files and logs: job seconds by rule, seconds in the kernel.

    ``python -m replicate.dev.bench --workflow results`` prints it.  Job seconds are Snakemake's
    ``benchmark:`` wall times, summed over every file under ``results/benchmarks/`` (so a results
    folder that has also built other targets, e.g. ``readings``, counts them too: measure a fresh
    clone's ``all_figures``).  Kernel seconds are the simulation jobs' "done in" lines: the time in
    ``shards.run_shard`` from the initial states to the last frame (numba's cache load of ~0.3 s per
    job included, file writing excluded).  ``share_outside_kernel`` = 1 - kernel s / job s: the share
    of the work that is not the simulation itself (process starts, imports, I/O, analysis, fits,
    plots, reports).
    """
    from pathlib import Path

    root = Path(results)
    by_rule: dict[str, list] = {}
    for f in sorted((root / "benchmarks").rglob("*.tsv")):
        rel = f.relative_to(root / "benchmarks").parts
        key = rel[0] if len(rel) > 1 else f.stem
        row = by_rule.setdefault(RULE_GROUPS.get(key, key), [0, 0.0])
        row[0] += 1
        row[1] += _job_seconds(f)
    sim_s = sum(_job_seconds(f) for f in (root / "benchmarks" / "simulate").rglob("*.tsv"))
    kernel_s = 0.0
    for f in (root / "logs" / "simulate").rglob("*.log"):
        for line in f.read_text().splitlines():
            if " done in " in line:
                kernel_s += float(line.split(" done in ")[1].split(" s")[0])
    job_s = sum(v[1] for v in by_rule.values())
    return {
        "job_s": round(job_s, 1),
        "simulate_job_s": round(sim_s, 1),
        "inside_run_shard_s": round(kernel_s, 1),
        "share_outside_kernel": round(1.0 - kernel_s / job_s, 3) if job_s > 0 else float("nan"),
        "by_rule": {
            k: {"jobs": n, "job_s": round(t, 1)} for k, (n, t) in sorted(by_rule.items(), key=lambda kv: -kv[1][1])
        },
    }


#: each rule group's script (workflow/scripts/): what a job of the group starts by importing
GROUP_SCRIPTS = {
    "simulation": "simulate.py",
    "sensitivity points": "sensitivity_point.py",
    "measure_target": "measure.py",
    "plot_target": "plot.py",
    "render_movies": "render_movie.py",
    "analyse_experiment, analyse_batch_*": "analyse.py",
    "report_section, report_index": "report_section.py",
    "sensitivity (summary and figures)": "sensitivity.py",
    "compile_kernels": "compile_kernels.py",
    "scorecard": "scorecard.py",
}


def script_imports(script) -> str:
    """The top-level imports of a workflow script (and its ``matplotlib.use`` call), as source: what
    a job of it runs before its own work."""
    import ast
    from pathlib import Path

    src = Path(script).read_text()
    keep = [n for n in ast.parse(src).body if isinstance(n, (ast.Import, ast.ImportFrom))
            or (isinstance(n, ast.Expr) and "matplotlib.use" in ast.get_source_segment(src, n))]
    return "\n".join(ast.get_source_segment(src, n) for n in keep)


def startup_seconds(script, repeats: int = 3) -> float:
    """The start-up cost of one job of ``script``: wall seconds of a fresh interpreter that imports
    what Snakemake's script preamble imports (``snakemake.script``) and the script's own top-level
    imports, then exits; the best of ``repeats``.  It leaves out what a job imports later (a fit's
    scipy, imported where it is used) and, for a report, the notebook kernel's start."""
    import subprocess
    import sys

    code = "import snakemake.script\n" + script_imports(script)
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True)
        best = min(best, time.perf_counter() - t)
    return best


def startup_floor(results="results", scripts=None, repeats: int = 3) -> dict:
    """:func:`workflow_time` with each rule group's start-up (:func:`startup_seconds` x its jobs)
    and what the share outside the kernel would be if every job started for free: ``floor_share`` =
    1 - kernel s / (job s - start-up s).  A lower bound on what shorter start-ups can buy."""
    from pathlib import Path

    scripts = Path(scripts) if scripts else ROOT / "workflow" / "scripts"
    w = workflow_time(results)
    per_job = {g: startup_seconds(scripts / f, repeats) for g, f in GROUP_SCRIPTS.items() if g in w["by_rule"]}
    start_s = sum(per_job[g] * w["by_rule"][g]["jobs"] for g in per_job)
    rest = w["job_s"] - start_s
    return dict(
        w,
        startup_per_job_s={g: round(v, 3) for g, v in per_job.items()},
        startup_s=round(start_s, 1),
        floor_share=round(1.0 - w["inside_run_shard_s"] / rest, 3) if rest > 0 else float("nan"),
    )


def print_startup_floor(results: str, repeats: int) -> None:
    f = startup_floor(results, repeats=repeats)
    print("| rule | jobs | job s | start-up s per job | start-up s |\n|---|---|---|---|---|")
    for k, v in f["by_rule"].items():
        s = f["startup_per_job_s"].get(k)
        cells = f"{s:.2f} | {s * v['jobs']:.1f}" if s is not None else "- | -"
        print(f"| {k} | {v['jobs']} | {v['job_s']:.1f} | {cells} |")
    print(
        f"start-up {f['startup_s']:.1f} s of {f['job_s']:.1f} job-s; in the kernel {f['inside_run_shard_s']:.1f} s; "
        f"share outside the kernel {100 * f['share_outside_kernel']:.1f} %, with every job starting for free "
        f"{100 * f['floor_share']:.1f} %"
    )


def print_workflow_time(results: str) -> None:
    w = workflow_time(results)
    print("| rule | jobs | job s |\n|---|---|---|")
    for k, v in w["by_rule"].items():
        print(f"| {k} | {v['jobs']} | {v['job_s']:.1f} |")
    print(f"| all | {sum(v['jobs'] for v in w['by_rule'].values())} | {w['job_s']:.1f} |")
    print(
        "in the kernel (shards.run_shard): "
        f"{w['inside_run_shard_s']:.1f} s of the simulation jobs' {w['simulate_job_s']:.1f} s; "
        f"share of job time outside the kernel: {100 * w['share_outside_kernel']:.1f} %"
    )


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rod-steps", type=float, default=2e7, help="rod-steps per measurement (default 2e7)")
    ap.add_argument("--dt", type=float, default=0.005, help="time step s (workflow default 0.005)")
    ap.add_argument("--record", type=float, default=0.1, help="recording interval s (workflow default 0.1)")
    ap.add_argument("--pe", type=float, default=13.0)
    ap.add_argument("--lanes", type=int, default=16, help="lanes of the headline figure (workflow: 16)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--interleaved", type=int, default=5,
                    help="repeats of the interleaved kernel/draws timing that gives the last line (default 5)")
    ap.add_argument(
        "--workflow",
        metavar="RESULTS",
        help="instead: job time by rule and the share outside the kernel of a built results folder",
    )
    ap.add_argument(
        "--startup",
        metavar="RESULTS",
        help="instead: --workflow's table with each rule's start-up cost (its script's imports in a fresh "
        "interpreter, best of --repeats) and the share outside the kernel if every job started for free",
    )
    a = ap.parse_args(argv)
    if a.workflow:
        print_workflow_time(a.workflow)
        return
    if a.startup:
        print_startup_floor(a.startup, a.repeats)
        return
    chamber = geometry.square(40.0)
    model = dynamics.RodModel.from_peclet(a.pe, dt=a.dt)
    dynamics.simulate_lanes(chamber, model, 10 * a.dt, np.random.default_rng(0), 2, record_interval=a.dt)  # compile
    free_space = geometry.square(4000.0)
    rows = {}
    for lanes in sorted({1, 8, 16, 64, 256, a.lanes}):
        dur = round(a.rod_steps / lanes * a.dt / a.record) * a.record
        t_run, c = _best_run(chamber, model, dur, lanes, a.record, a.repeats)
        t_free, cf = _best_run(free_space, model, dur, lanes, a.record, a.repeats)
        free_ns = t_free / cf["steps"] * 1e9
        wall = c["contact_steps"] + c["tail_rejections"]
        wall_ns = (t_run - (c["steps"] - wall) * free_ns * 1e-9) / max(wall, 1) * 1e9
        rows[lanes] = (t_run / c["steps"] * 1e9, free_ns, wall_ns, wall / c["steps"], c)
        print(
            f"lanes {lanes:4d}: {rows[lanes][0]:6.1f} ns/step, free step {free_ns:6.1f} ns, "
            f"wall step {wall_ns:6.1f} ns ({100 * wall / c['steps']:.1f} % of steps)"
        )
    kernel_ns, _, _, _, counters = rows[a.lanes]
    steps = counters["steps"]
    tries = steps + counters["tail_rejections"]
    per_try = 4 if model.D_l > 0 else 3
    vec, scal = rng_cost_ns(per_try * tries)
    rng_ns = min(vec, scal) * per_try * tries / steps
    print(
        f"square 40 mm, Pe={a.pe:g}, dt={a.dt:g} s, record every {a.record:g} s, {a.lanes} lanes, {steps} steps, "
        f"counters {counters}"
    )
    print(
        f"rng per normal: numpy vectorised {vec:.2f} ns, numba scalar {scal:.2f} ns; {per_try} normals per try, "
        f"{tries / steps:.4f} tries per step"
    )
    print(f"ratio against NumPy's vectorised draws: {kernel_ns / (vec * per_try * tries / steps):.2f}")
    for name, ns in fast_route_ns(repeats=a.repeats).items():
        print(f"fast head-rule route in isolation ({name}): {ns:.1f} ns per call")
    print(f"best of {a.repeats}: kernel {kernel_ns:.2f} ns per rod-step, draws {rng_ns:.2f} ns: ratio "
          f"{kernel_ns / rng_ns:.2f}")
    dur = round(a.rod_steps / a.lanes * a.dt / a.record) * a.record
    il = interleaved(chamber, model, dur, a.lanes, a.record, a.interleaved)
    print(f"interleaved x {a.interleaved}: kernel {', '.join(f'{x:.1f}' for x in il['kernel_ns'])} ns (median "
          f"{il['kernel_median']:.2f}, spread {100 * il['kernel_spread']:.0f} %); draws "
          f"{', '.join(f'{x:.1f}' for x in il['draws_ns'])} ns (median {il['draws_median']:.2f}, spread "
          f"{100 * il['draws_spread']:.0f} %); ratios {', '.join(f'{x:.2f}' for x in il['ratios'])}")
    print(
        f"bench: kernel_ns_per_step={il['kernel_median']:.2f} rng_ns_per_step={il['draws_median']:.2f} "
        f"ratio={il['ratio_of_medians']:.2f} steps_per_s={1e9 / il['kernel_median']:.3e} "
        f"repeats={a.interleaved} kernel_spread={il['kernel_spread']:.3f} draws_spread={il['draws_spread']:.3f}"
    )


if __name__ == "__main__":
    main()
