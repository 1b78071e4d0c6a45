rule compile_kernels:
    input:
        P.sources("compile_kernels.py"),
    output:
        touch("results/.kernels_compiled"),
    log:
        "results/logs/compile_kernels.log",
    benchmark:
        "results/benchmarks/compile_kernels.tsv"
    script:
        "../scripts/compile_kernels.py"


# One shard per job, keyed by what it computes (replicate.scenarios.sim_key: shared by every scenario); the long runs in a rule of their own with a higher priority, so that Snakemake
# (which does not know how long a job takes) starts them first and the short jobs fill the cores
# around them, instead of one long run left alone at the end (measured: 20 s with one core idle).
# Every simulation ranks above the analyses, plots and reports (priority 0), which wait for them
# anyway: a batch of small runs started last held up its target's whole chain (measured in a fresh
# clone: fig5's batch started at 160 s, and all_figures ended 23 s later, one core mostly idle).
# Which of them makes a shard (replicate.batching): simulate_rod's key matches any key, and a batch
# rule below (or readings_simulate_*) makes its keys by the ruleorder clauses the Snakefile declares
# (replicate.workflow_plan.rule_orders); simulate_rod_long's key is constrained to P.layout.long, an alternation of its keys (two
# rules with wildcards and one output pattern are split by nothing else that keeps the rule names),
# and the ruleorder gives it those over simulate_rod.
ruleorder: simulate_rod_long > simulate_rod


for _name, _key, _priority in (("simulate_rod", r"[^/]+", 1), ("simulate_rod_long", P.long_keys_re, 10)):

    rule:
        name:
            _name
        input:
            compiled="results/.kernels_compiled",
            src=P.sources("simulate.py"),
        output:
            "results/sim/{key}/shard{shard}.npz",
        log:
            "results/logs/simulate/{key}/shard{shard}.log",
        benchmark:
            "results/benchmarks/simulate/{key}/shard{shard}.tsv"
        wildcard_constraints:
            shard=r"\d+",
            key=_key,
        priority: _priority
        resources:
            runtime=lambda w: P.sim_runtime(w.key),
        params:
            spec=lambda w: P.spec_of(w.key),
        script:
            "../scripts/simulate.py"


for _variant, _keys in P.layout.sim_batches.items():

    rule:
        name:
            f"simulate_batch_{_variant}"
        input:
            compiled="results/.kernels_compiled",
            src=P.sources("simulate_batch.py"),
        output:
            [f for k in _keys for f in P.shards_of_key(k)],
        log:
            f"results/logs/simulate/batch_{_variant}.log",
        benchmark:
            f"results/benchmarks/simulate/batch_{_variant}.tsv"
        priority: P.layout.sim_batch_priority[_variant]
        resources:
            runtime=P.layout.sim_batch_runtime[_variant],
        params:
            specs=[P.spec_of(k) for k in _keys],
            shards=[P.shards_of_key(k) for k in _keys],
        script:
            "../scripts/simulate_batch.py"


onstart:
    # Temporary files a killed job left (SIGKILL runs no cleanup): with the lock held and before
    # any job of this run starts, none of them has a live writer (simio.remove_stale_parts).
    from replicate import simio

    for _f in simio.remove_stale_parts("results") if os.path.isdir("results") else []:
        logger.info(f"removed {_f}, left by an interrupted write")
    # the shards' readable record of what their key stands for: one that says otherwise is rewritten
    for _f in simio.refresh_spec_records(P.all_specs(), "results/sim") if os.path.isdir("results/sim") else []:
        logger.warning(f"{_f} did not say what its key stands for: rewritten from the plan")
