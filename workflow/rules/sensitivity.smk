rule sensitivity_point:
    """A variant with runs of its own (a model choice, or sampling finer than the default frames)."""
    input:
        shards=lambda w: [s for e in sens_experiments(w.variant) for s in shards_of(e)],
        src=SENS_SRC,
    output:
        "results/sensitivity/points/{variant}.json",
    params:
        points=lambda w: {w.variant: sens_point_params(w.variant)},
    log:
        "results/logs/sensitivity/{variant}.log",
    benchmark:
        "results/benchmarks/sensitivity/{variant}.tsv"
    wildcard_constraints:
        variant="|".join(re.escape(v) for v in SENS_OWN) or "^$",
    script:
        "../scripts/sensitivity_point.py"


rule sensitivity_reanalysis:
    """Every variant that re-analyses the default runs, in one job (the runs are read once)."""
    input:
        shards=[s for e in sens_experiments("default") for s in shards_of(e)],
        src=SENS_SRC,
    output:
        [f"results/sensitivity/points/{v}.json" for v in SENS_SHARED],
    params:
        points={v: sens_point_params(v) for v in SENS_SHARED},
    log:
        "results/logs/sensitivity/reanalysis.log",
    benchmark:
        "results/benchmarks/sensitivity/reanalysis.tsv"
    script:
        "../scripts/sensitivity_point.py"


rule sensitivity:
    input:
        points=expand("results/sensitivity/points/{variant}.json", variant=SENS["variants"]),
        src=SENS_SRC + [PKG + "plotting.py", PKG + "config.py"],
    output:
        metrics="results/metrics/sensitivity.json",
        table="results/sensitivity/ranking.md",
        png="results/figures/sensitivity.png",
        pdf="results/figures/sensitivity.pdf",
        dt_png="results/figures/sensitivity_dt.png",
        dt_pdf="results/figures/sensitivity_dt.pdf",
    params:
        dt_default=CFG["model"]["dt_s"],
        finest=f"dt{min(CFG['sensitivity']['dt_s']):g}" if CFG["sensitivity"]["dt_s"] else "default",
    log:
        "results/logs/sensitivity/summary.log",
    benchmark:
        "results/benchmarks/sensitivity_summary.tsv"
    script:
        "../scripts/sensitivity.py"
