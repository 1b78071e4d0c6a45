rule analyse_experiment:
    input:
        shards=lambda w: shards_of_key(ANALYSES[w.akey]["sim"]),
        src=ANALYSIS_SRC,
    output:
        "results/analysis/{akey}.npz",
    log:
        "results/logs/analyse/{akey}.log",
    benchmark:
        "results/benchmarks/analyse/{akey}.tsv"
    wildcard_constraints:
        akey=r"[^/]+",  # any key: a batch rule's outputs are its own (jobs.smk)
    params:
        spec=lambda w: ANALYSES[w.akey]["spec"],
        analysis=lambda w: ANALYSES[w.akey]["analysis"],
    script:
        "../scripts/analyse.py"


# the analysed runs of one simulation batch in one job (replicate.batching: LAYOUT.analysis_batches)
for _batch, _exps in LAYOUT.analysis_batches.items():

    rule:
        name:
            f"analyse_batch_{_batch}"
        input:
            shards=[f for a in _exps for f in shards_of_key(ANALYSES[a]["sim"])],
            src=ANALYSIS_BATCH_SRC,
        output:
            ["results/analysis/{}.npz".format(a) for a in _exps],
        log:
            f"results/logs/analyse/batch_{_batch}.log",
        benchmark:
            f"results/benchmarks/analyse/batch_{_batch}.tsv"
        params:
            specs=[ANALYSES[a]["spec"] for a in _exps],
            analyses=[ANALYSES[a]["analysis"] for a in _exps],
            shards=[shards_of_key(ANALYSES[a]["sim"]) for a in _exps],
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
        target="|".join(TARGETS),
        root=ROOT_RE,
    # one param per part (workflow/scripts/measure.py's PARTS), so that "Params have changed" shows the part that
    # changed, not the whole dict (issue 52: a d_c override printed 15 kB of every run's spec)
    params:
        target=lambda w: w.target,
        target_config=lambda w: measure_params(w.target, w.root)["target_config"],
        analysis=lambda w: measure_params(w.target, w.root)["analysis"],
        model=lambda w: measure_params(w.target, w.root)["model"],
        roles=lambda w: measure_params(w.target, w.root)["roles"],
        experiments=lambda w: measure_params(w.target, w.root)["experiments"],
        analysed=lambda w: measure_params(w.target, w.root)["analysed"],
        framed=lambda w: measure_params(w.target, w.root)["framed"],
    script:
        "../scripts/measure.py"
