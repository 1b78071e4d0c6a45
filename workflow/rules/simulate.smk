rule compile_kernels:
    input:
        KERNEL_SRC,
    output:
        touch("results/.kernels_compiled"),
    log:
        "results/logs/compile_kernels.log",
    benchmark:
        "results/benchmarks/compile_kernels.tsv"
    script:
        "../scripts/compile_kernels.py"


rule simulate_rod:
    input:
        compiled="results/.kernels_compiled",
        src=SIM_SRC,
    output:
        "results/sim/{experiment}/shard{shard}.npz",
    log:
        "results/logs/simulate/{experiment}/shard{shard}.log",
    benchmark:
        "results/benchmarks/simulate/{experiment}/shard{shard}.tsv"
    wildcard_constraints:
        shard=r"\d+",
        experiment=SINGLE_EXPERIMENT,
    resources:
        runtime=lambda w: sim_runtime_min([w.experiment], per_shard=True),
    params:
        spec=lambda w: EXPERIMENTS[w.experiment],
    script:
        "../scripts/simulate.py"


for _variant, _exps in SIM_BATCHES.items():

    rule:
        name:
            f"simulate_batch_{_variant}"
        input:
            compiled="results/.kernels_compiled",
            src=SIM_BATCH_SRC,
        output:
            [f for e in _exps for f in shards_of(e)],
        log:
            f"results/logs/simulate/batch_{_variant}.log",
        benchmark:
            f"results/benchmarks/simulate/batch_{_variant}.tsv"
        resources:
            runtime=sim_runtime_min(_exps),
        params:
            specs=[EXPERIMENTS[e] for e in _exps],
        script:
            "../scripts/simulate_batch.py"
