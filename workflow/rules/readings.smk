# The readings search (replicate.readings): not part of all_figures.  Every reading's runs are
# simulated by the simulate rules and analysed by analysis rules, through the shared caches
# (results/sim/<key>/, results/analysis/<akey>.npz): no job simulates inside an analysis or a fit.
# Screening: one analysis job per simulation point (its runs under every analysis point), one fit
# job per point; the leaders are chosen by a checkpoint, then refined (their runs planned when the
# checkpoint has run: also at parse time, for the jobs of a cluster, once its output exists).
import json

from replicate import readings as rreadings

READINGS = CFG["readings"]
READINGS_KEEP = READINGS["refine"]["keep"]
READINGS_CFG = {k: CFG[k] for k in ("seed", "model", "analysis", "chambers", "readings")}
READINGS_LEADERS = "results/readings/leaders.json"


READINGS_POINTS = rreadings.screening(READINGS_CFG)
READINGS_FILES = [readings_register(pp) for pp in READINGS_POINTS]


if os.path.exists(READINGS_LEADERS):  # a cluster job parses the workflow again: the refined runs' specs
    with open(READINGS_LEADERS) as _fh:
        for _k, _lead in enumerate(json.load(_fh)):
            readings_register(rreadings.refinement(READINGS_CFG, _lead, _k))


for _i, _files in enumerate(READINGS_FILES):
    _akeys = sorted({p for per in _files for p in per.values()})

    rule:
        name:
            f"readings_analyse_{_i}"
        input:
            shards=sorted({f for p in _akeys for f in shards_of_key(ANALYSES[Path(p).stem]["sim"])}),
            src=ANALYSIS_BATCH_SRC,
        output:
            _akeys,
        log:
            f"results/logs/readings/analyse{_i}.log",
        benchmark:
            f"results/benchmarks/readings/analyse{_i}.tsv"
        params:
            specs=[ANALYSES[Path(p).stem]["spec"] for p in _akeys],
            analyses=[ANALYSES[Path(p).stem]["analysis"] for p in _akeys],
            shards=[shards_of_key(ANALYSES[Path(p).stem]["sim"]) for p in _akeys],
        script:
            "../scripts/analyse_batch.py"


READINGS_SRC = sources("readings_point.py")


rule readings_point:
    input:
        analyses=lambda w: sorted({p for per in READINGS_FILES[int(w.i)] for p in per.values()}),
        src=READINGS_SRC,
    output:
        "results/readings/points/sim{i}.json",
    log:
        "results/logs/readings/sim{i}.log",
    benchmark:
        "results/benchmarks/readings/sim{i}.tsv"
    wildcard_constraints:
        i=r"\d+",
    params:
        cfg=READINGS_CFG,
        point=lambda w: READINGS_POINTS[int(w.i)],
        files=lambda w: READINGS_FILES[int(w.i)],
    script:
        "../scripts/readings_point.py"


checkpoint readings_leaders:
    """The screening's best readings by calibration score (pre-registered: replicate.readings.leaders)."""
    input:
        points=expand("results/readings/points/sim{i}.json", i=range(len(READINGS_POINTS))),
        src=READINGS_SRC,
    output:
        READINGS_LEADERS,
    log:
        "results/logs/readings/leaders.log",
    params:
        keep=READINGS_KEEP,
    script:
        "../scripts/readings_leaders.py"


rule readings_refine:
    input:
        leaders=READINGS_LEADERS,
        analyses=lambda w: sorted(readings_refined(int(w.k))[1][0].values()),
        src=READINGS_SRC,
    output:
        "results/readings/refined/leader{k}.json",
    log:
        "results/logs/readings/leader{k}.log",
    benchmark:
        "results/benchmarks/readings/leader{k}.tsv"
    wildcard_constraints:
        k=r"\d+",
    params:
        cfg=READINGS_CFG,
        point=lambda w: readings_refined(int(w.k))[0],
        files=lambda w: readings_refined(int(w.k))[1],
        lead=lambda w: readings_refined(int(w.k))[2],
    script:
        "../scripts/readings_point.py"


rule readings:
    input:
        points=expand("results/readings/points/sim{i}.json", i=range(len(READINGS_POINTS))),
        refined=expand("results/readings/refined/leader{k}.json", k=range(READINGS_KEEP)),
        src=sources("readings.py"),
    output:
        table="results/readings/table.md",
        csv="results/readings/table.csv",
        summary="results/readings/summary.md",
        best="results/readings/best_reading.yaml",
        png="results/figures/readings.png",
        pdf="results/figures/readings.pdf",
    log:
        "results/logs/readings/summary.log",
    benchmark:
        "results/benchmarks/readings/summary.tsv"
    params:
        cfg=READINGS_CFG,
    script:
        "../scripts/readings.py"
