rule plot_target:
    input:
        plotdata="results/plotdata/{target}.npz",
        metrics="results/metrics/{target}.json",
        src=lambda w: PLOT_SRC[w.target],
    output:
        png=report("results/figures/{target}.png", caption="../report/figure.rst", category="Figures"),
        pdf="results/figures/{target}.pdf",
    log:
        "results/logs/plot/{target}.log",
    benchmark:
        "results/benchmarks/plot/{target}.tsv"
    wildcard_constraints:
        target="|".join(TARGETS),
    params:
        caption=lambda w: CAPTIONS[w.target],
    script:
        "../scripts/plot.py"
