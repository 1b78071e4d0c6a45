for _batch, _variants in SENS_BATCHES.items():

    rule:
        """Points of several variants in one job: "reanalysis" re-analyses the default runs
        (read once; analyses shared by variants that differ only in their fits), "own_*" the
        variants with runs of their own."""
        name:
            f"sensitivity_{_batch}"
        input:
            shards=sens_batch_shards(_batch),
            src=SENS_SRC,
        output:
            [f"results/sensitivity/points/{v}.json" for v in _variants],
        log:
            f"results/logs/sensitivity/{_batch}.log",
        benchmark:
            f"results/benchmarks/sensitivity/{_batch}.tsv"
        priority: 5  # 6-20 s each: started as soon as their runs exist, not left for the end
        params:
            points={v: sens_point_params(v) for v in _variants},
        script:
            "../scripts/sensitivity_point.py"


rule sensitivity:
    input:
        points=expand("results/sensitivity/points/{variant}.json", variant=SENS["variants"]),
        src=SENS_SUMMARY_SRC,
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
        dt_default=CFG["model"]["dt_s"],
        finest=f"dt{min(CFG['sensitivity']['dt_s']):g}" if CFG["sensitivity"]["dt_s"] else "default",
    script:
        "../scripts/sensitivity.py"


rule sensitivity_dt:
    """The convergence-in-dt figure, beside the summary (the two figures take seconds each to draw)."""
    input:
        points=expand("results/sensitivity/points/{variant}.json", variant=SENS["variants"]),
        src=SENS_SUMMARY_SRC,
    output:
        png="results/figures/sensitivity_dt.png",
        pdf="results/figures/sensitivity_dt.pdf",
    log:
        "results/logs/sensitivity/dt.log",
    benchmark:
        "results/benchmarks/sensitivity_dt.tsv"
    params:
        dt_default=CFG["model"]["dt_s"],
        finest=f"dt{min(CFG['sensitivity']['dt_s']):g}" if CFG["sensitivity"]["dt_s"] else "default",
    script:
        "../scripts/sensitivity.py"
