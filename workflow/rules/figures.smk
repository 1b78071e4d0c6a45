rule plot_target:
    input:
        plotdata="{root}/plotdata/{target}.npz",
        metrics="{root}/metrics/{target}.json",
        src=lambda w: PLOT_SRC[w.target],
    output:
        png=report("{root}/figures/{target}.png", caption="../report/figure.rst", category="Figures"),
        pdf="{root}/figures/{target}.pdf",
    log:
        "{root}/logs/plot/{target}.log",
    benchmark:
        "{root}/benchmarks/plot/{target}.tsv"
    wildcard_constraints:
        target="|".join(TARGETS),
        root=ROOT_RE,
    params:
        caption=lambda w: CAPTIONS[w.root][w.target],
    script:
        "../scripts/plot.py"
