def target_extra_outputs(target, root=ACTIVE):
    """What a target builds besides its figure and metrics (a module's ``outputs(cfg, root)``: the movies)."""
    fig = figures.REGISTRY.get(target)  # (the sensitivity section's "target" is no figure module)
    return fig.outputs(CFGS[root], root) if fig is not None and fig.outputs is not None else []


def target_outputs(target, root=ACTIVE):
    return [f"{root}/figures/{target}.png", f"{root}/figures/{target}.pdf", f"{root}/metrics/{target}.json"] + target_extra_outputs(target, root)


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
        caption=lambda w: CAPTIONS[w.target],
    script:
        "../scripts/plot.py"
