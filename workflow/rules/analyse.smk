rule analyse_experiment:
    input:
        shards=lambda w: P.shards_of_key(P.analyses[w.akey]["sim"]),
        src=P.sources("analyse.py"),
    output:
        "results/analysis/{akey}.npz",
    log:
        "results/logs/analyse/{akey}.log",
    benchmark:
        "results/benchmarks/analyse/{akey}.tsv"
    wildcard_constraints:
        akey=r"[^/]+",  # any key: a batch rule ranks above this one for its own (the Snakefile's ruleorder)
    params:
        spec=lambda w: P.analyses[w.akey]["spec"],
        analysis=lambda w: P.analyses[w.akey]["analysis"],
    script:
        "../scripts/analyse.py"


# the analysed runs of one simulation batch in one job (replicate.batching: P.layout.analysis_batches)
for _batch, _exps in P.layout.analysis_batches.items():

    rule:
        name:
            f"analyse_batch_{_batch}"
        input:
            shards=[f for a in _exps for f in P.shards_of_key(P.analyses[a]["sim"])],
            src=P.sources("analyse_batch.py"),
        output:
            ["results/analysis/{}.npz".format(a) for a in _exps],
        log:
            f"results/logs/analyse/batch_{_batch}.log",
        benchmark:
            f"results/benchmarks/analyse/batch_{_batch}.tsv"
        params:
            specs=[P.analyses[a]["spec"] for a in _exps],
            analyses=[P.analyses[a]["analysis"] for a in _exps],
            shards=[P.shards_of_key(P.analyses[a]["sim"]) for a in _exps],
        script:
            "../scripts/analyse_batch.py"


rule measure_target:
    input:
        unpack(measure_inputs),
    output:
        metrics="{root}/metrics/{target}.json",
        plotdata="{root}/plotdata/{target}.npz",
    log:
        "{root}/logs/measure/{target}.log",
    benchmark:
        "{root}/benchmarks/measure/{target}.tsv"
    wildcard_constraints:
        target="|".join(P.targets),
        root=P.root_re,
    # one param per part (workflow/scripts/measure.py's PARTS), so that "Params have changed" shows the part that
    # changed, not the whole dict (issue 52: a d_c override printed 15 kB of every run's spec)
    params:
        target=lambda w: w.target,
        target_config=lambda w: P.measure_params(w.target, w.root)["target_config"],
        analysis=lambda w: P.measure_params(w.target, w.root)["analysis"],
        model=lambda w: P.measure_params(w.target, w.root)["model"],
        roles=lambda w: P.measure_params(w.target, w.root)["roles"],
        experiments=lambda w: P.measure_params(w.target, w.root)["experiments"],
        analysed=lambda w: P.measure_params(w.target, w.root)["analysed"],
        framed=lambda w: P.measure_params(w.target, w.root)["framed"],
    script:
        "../scripts/measure.py"
