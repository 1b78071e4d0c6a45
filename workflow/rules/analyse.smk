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
    wildcard_constraints:
        experiment=SINGLE_ANALYSIS,
    params:
        spec=lambda w: EXPERIMENTS[w.experiment],
        analysis=CFG["analysis"],
    script:
        "../scripts/analyse.py"


# the analysed runs of one simulation batch in one job (common.smk, ANALYSIS_BATCHES)
for _batch, _exps in ANALYSIS_BATCHES.items():

    rule:
        name:
            f"analyse_batch_{_batch}"
        input:
            shards=[f for e in _exps for f in shards_of(e)],
            src=ANALYSIS_BATCH_SRC,
        output:
            ["results/analysis/{}.npz".format(e) for e in _exps],
        log:
            f"results/logs/analyse/batch_{_batch}.log",
        benchmark:
            f"results/benchmarks/analyse/batch_{_batch}.tsv"
        params:
            specs=[EXPERIMENTS[e] for e in _exps],
            analysis=CFG["analysis"],
        script:
            "../scripts/analyse_batch.py"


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
