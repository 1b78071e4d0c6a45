# The readings search (replicate.readings): not part of all_figures.  One job per simulation point
# (its runs simulated once, every analysis point re-analysing them), one per refined leader, then
# the table, the figures and the summary.
READINGS = CFG["readings"]
READINGS_N = READINGS["design"]["n_simulation"]
READINGS_KEEP = READINGS["refine"]["keep"]
READINGS_CFG = {k: CFG[k] for k in ("seed", "model", "analysis", "chambers", "readings")}


rule readings_point:
    input:
        compiled="results/.kernels_compiled",
        src=sources("readings_point.py"),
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
    script:
        "../scripts/readings_point.py"


rule readings_refine:
    input:
        points=expand("results/readings/points/sim{i}.json", i=range(READINGS_N)),
        src=sources("readings_point.py"),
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
    script:
        "../scripts/readings_point.py"


rule readings:
    input:
        points=expand("results/readings/points/sim{i}.json", i=range(READINGS_N)),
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
