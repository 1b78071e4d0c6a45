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
    params:
        spec=lambda w: EXPERIMENTS[w.experiment],
    log:
        "results/logs/simulate/{experiment}/shard{shard}.log",
    benchmark:
        "results/benchmarks/simulate/{experiment}/shard{shard}.tsv"
    wildcard_constraints:
        shard=r"\d+",
    script:
        "../scripts/simulate.py"
