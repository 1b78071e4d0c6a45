rule plot_target:
    input:
        plotdata="results/plotdata/{target}.npz",
        metrics="results/metrics/{target}.json",
        src=PLOT_SRC,
    output:
        png="results/figures/{target}.png",
        pdf="results/figures/{target}.pdf",
    log:
        "results/logs/plot/{target}.log",
    wildcard_constraints:
        target="|".join(TARGETS),
    script:
        "../scripts/plot.py"
