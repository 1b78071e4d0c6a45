rule plot_target:
    input:
        plotdata="{root}/plotdata/{target}.npz",
        metrics="{root}/metrics/{target}.json",
        src=lambda w: P.plot_src(w.target),
    output:
        png=report("{root}/figures/{target}.png", caption="../report/figure.rst", category="Figures"),
        pdf="{root}/figures/{target}.pdf",
    log:
        "{root}/logs/plot/{target}.log",
    benchmark:
        "{root}/benchmarks/plot/{target}.tsv"
    wildcard_constraints:
        target="|".join(P.targets),
        root=P.root_re,
    params:
        caption=lambda w: P.captions[w.root][w.target],
        part="main",
    script:
        "../scripts/plot.py"


rule plot_supplement:
    """A target's supplementary figure (figures.Figure.SUPPLEMENT), from the plot data of its article figure."""
    input:
        plotdata="{root}/plotdata/{target}.npz",
        metrics="{root}/metrics/{target}.json",
        src=lambda w: P.plot_src(w.target),
    output:
        png="{root}/figures/{target}_si.png",
        pdf="{root}/figures/{target}_si.pdf",
    log:
        "{root}/logs/plot/{target}_si.log",
    benchmark:
        "{root}/benchmarks/plot/{target}_si.tsv"
    wildcard_constraints:
        target=P.supplement_re,
        root=P.root_re,
    params:
        caption=lambda w: P.captions[w.root][w.target],
        part="supplement",
    script:
        "../scripts/plot.py"
