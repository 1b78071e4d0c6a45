# The sensitivity study (results/'s only): its runs, analyses, groups and batches are the layout's
# (replicate.batching: P.layout.sens_*)


# the study's analyses that no target uses, in groups (P.layout.sens_analysis_groups)
for _group, _akeys in P.layout.sens_analysis_groups.items():

    rule:
        name:
            f"analyse_{_group}"
        input:
            shards=sorted({f for a in _akeys for f in P.shards_of_key(P.analyses[a]["sim"])}),
            src=P.sources("analyse_batch.py"),
        output:
            [f"results/analysis/{a}.npz" for a in _akeys],
        log:
            f"results/logs/analyse/{_group}.log",
        benchmark:
            f"results/benchmarks/analyse/{_group}.tsv"
        priority: 5
        params:
            specs=[P.analyses[a]["spec"] for a in _akeys],
            analyses=[P.analyses[a]["analysis"] for a in _akeys],
            shards=[P.shards_of_key(P.analyses[a]["sim"]) for a in _akeys],
        script:
            "../scripts/analyse_batch.py"


for _batch, _variants in P.layout.sens_batches.items():

    rule:
        """Points of several variants in one job: the numbers of each from the analyses of its runs
        (the same measure functions as the figures'); "reanalysis" the variants of the default
        runs, "own_*" the variants with runs of their own."""
        name:
            f"sensitivity_{_batch}"
        input:
            analyses=list(P.layout.sens_batch_analyses[_batch]),
            src=P.sources("sensitivity_point.py"),
        output:
            [f"results/sensitivity/points/{v}.json" for v in _variants],
        log:
            f"results/logs/sensitivity/{_batch}.log",
        benchmark:
            f"results/benchmarks/sensitivity/{_batch}.tsv"
        priority: 5  # 6-20 s each: started as soon as their runs exist, not left for the end
        params:
            points={v: P.layout.sens_points[v] for v in _variants},
        script:
            "../scripts/sensitivity_point.py"


rule sensitivity:
    input:
        points=expand("results/sensitivity/points/{variant}.json", variant=P.layout.sens_variants),
        src=P.study_src("sensitivity.py", "sensitivity", style=True),
    output:
        metrics="results/metrics/sensitivity.json",
        table="results/sensitivity/ranking.md",
        png="results/figures/sensitivity.png",
        pdf="results/figures/sensitivity.pdf",
    log:
        "results/logs/sensitivity/summary.log",
    benchmark:
        "results/benchmarks/sensitivity_summary.tsv"
    params:
        dt_default=P.cfgs[P.default_root]["model"]["dt_s"],
        finest=P.layout.sens_finest_dt,
    script:
        "../scripts/sensitivity.py"


rule sensitivity_dt:
    """The convergence-in-dt figure, beside the summary (the two figures take seconds each to draw)."""
    input:
        points=expand("results/sensitivity/points/{variant}.json", variant=P.layout.sens_variants),
        src=P.study_src("sensitivity.py", "sensitivity", style=True),
    output:
        png="results/figures/sensitivity_dt.png",
        pdf="results/figures/sensitivity_dt.pdf",
    log:
        "results/logs/sensitivity/dt.log",
    benchmark:
        "results/benchmarks/sensitivity_dt.tsv"
    params:
        dt_default=P.cfgs[P.default_root]["model"]["dt_s"],
        finest=P.layout.sens_finest_dt,
    script:
        "../scripts/sensitivity.py"
