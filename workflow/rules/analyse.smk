rule analyse_experiment:
    input:
        shards=lambda w: shards_of(w.experiment),
        src=ANALYSIS_SRC,
    output:
        "results/analysis/{experiment}.npz",
    log:
        "results/logs/analyse/{experiment}.log",
    benchmark:
        "results/benchmarks/analyse/{experiment}.tsv"
    params:
        spec=lambda w: EXPERIMENTS[w.experiment],
        analysis=CFG["analysis"],
    script:
        "../scripts/analyse.py"


rule measure_target:
    input:
        unpack(measure_inputs),
    output:
        metrics="results/metrics/{target}.json",
        plotdata="results/plotdata/{target}.npz",
    log:
        "results/logs/measure/{target}.log",
    benchmark:
        "results/benchmarks/measure/{target}.tsv"
    wildcard_constraints:
        target="|".join(TARGETS),
    params:
        p=lambda w: measure_params(w.target),
    script:
        "../scripts/measure.py"
