# The readings search (replicate.readings): not part of all_figures.  Every reading's runs are
# simulated by simulate rules into the shared shard cache (results/sim/<key>/): no job simulates
# inside an analysis or a fit.
# Screening: per (screening, dt) one job simulates its cells' Pe sweeps (readings_simulate_*) and one
# analyses them under every distinct analysis (readings_screen_*).  A checkpoint (readings_topup)
# gives every cell with a reading above screening.max_rel_se one more Pe_main run (simulate_rod), and
# readings_rescreen evaluates those readings again with it.  The calibrated readings are chosen by a
# checkpoint (readings_calibrated), which plans the refinement: per cell, runs simulated by
# simulate_rod and one job evaluating its calibrated readings (readings_refine).  A last checkpoint
# (readings_refine_more) gives the cells with an evaluation short of the statistics a second round of
# rods (readings_refine2, on both rounds' rods).  A run planned by a checkpoint is found by its key in
# the checkpoint's output (replicate.workflow_plan.WorkflowPlan.spec_of): nothing is registered.

for _i, _g in enumerate(P.readings_groups):
    _specs = P.group_runs(_g)
    _files = P.shard_files(_specs)

    rule:
        name:
            f"readings_simulate_{_g['name']}"
        input:
            compiled="results/.kernels_compiled",
            src=P.sources("simulate_batch.py"),
        output:
            [f for e in _specs for f in _files[e]],
        log:
            f"results/logs/readings/simulate_{_g['name']}.log",
        benchmark:
            f"results/benchmarks/readings/simulate_{_g['name']}.tsv"
        priority: 5
        resources:
            runtime=P.layout.readings_runtime[_g["name"]],
        params:
            specs=list(_specs.values()),
            shards=[_files[e] for e in _specs],
        script:
            "../scripts/simulate_batch.py"

    rule:
        name:
            f"readings_screen_{_g['name']}"
        input:
            shards=[f for e in _specs for f in _files[e]],
            src=P.sources("readings_screen.py"),
        output:
            rows=P.readings_screens()[_i],
            stays=P.readings_screens()[_i].replace(".json", ".stays.npz"),
        log:
            f"results/logs/readings/screen_{_g['name']}.log",
        benchmark:
            f"results/benchmarks/readings/screen_{_g['name']}.tsv"
        resources:
            # the longest screening job: 805 s, peak 1070 MB (2026-12-22, 2-core VM; python -m
            # replicate.dev.resources): a cluster's default 5 min would kill it
            runtime=60,
            mem_mb=3072,
        params:
            cfg=P.readings_cfg,
            group=_g,
            shards=_files,
        script:
            "../scripts/readings_screen.py"


checkpoint readings_topup:
    """The cells with a reading above screening.max_rel_se and their top-up runs (replicate.readings.topup_plan)."""
    input:
        screens=P.readings_screens(),
        src=P.sources("readings_screen.py"),
    output:
        workflow_plan.TOPUP,
    log:
        "results/logs/readings/topup.log",
    params:
        cfg=P.readings_cfg,
    script:
        "../scripts/readings_topup.py"


rule readings_rescreen:
    input:
        rows="results/readings/screen/{g}.json",
        stays="results/readings/screen/{g}.stays.npz",
        plan=workflow_plan.TOPUP,
        shards=lambda w: sorted(f for fs in readings_topup_shards(w.g).values() for f in fs),
        src=P.sources("readings_screen.py"),
    output:
        "results/readings/screen/final/{g}.json",
    log:
        "results/logs/readings/rescreen_{g}.log",
    benchmark:
        "results/benchmarks/readings/rescreen_{g}.tsv"
    wildcard_constraints:
        g=P.readings_groups_re,
    params:
        cfg=P.readings_cfg,
        group=lambda w: P.readings_groups_by_name[w.g],
        topups=lambda w: readings_topups(w.g),
        shards=lambda w: readings_topup_shards(w.g),
    script:
        "../scripts/readings_rescreen.py"


checkpoint readings_calibrated:
    """Every reading calibrated in any screening, by cell: the refinement's plan (replicate.readings.refinement_plan)."""
    input:
        screens=P.readings_screens(final=True),
        src=P.sources("readings_refine.py"),
    output:
        workflow_plan.CALIBRATED,
    log:
        "results/logs/readings/calibrated.log",
    params:
        cfg=P.readings_cfg,
    script:
        "../scripts/readings_calibrated.py"


rule readings_refine:
    input:
        plan=workflow_plan.CALIBRATED,
        shards=lambda w: sorted(f for fs in P.shard_files(readings_plan()[int(w.c)]["runs"]["specs"]).values() for f in fs),
        src=P.sources("readings_refine.py"),
    output:
        "results/readings/refined/cell{c}.json",
    log:
        "results/logs/readings/refine{c}.log",
    benchmark:
        "results/benchmarks/readings/refine{c}.tsv"
    wildcard_constraints:
        c=r"\d+",
    params:
        cfg=P.readings_cfg,
        cell=lambda w: readings_plan()[int(w.c)],
        shards=lambda w: P.shard_files(readings_plan()[int(w.c)]["runs"]["specs"]),
    script:
        "../scripts/readings_refine.py"


checkpoint readings_refine_more:
    """The refined cells with an evaluation short of the statistics and their second round's runs (replicate.readings.refine_more_plan)."""
    input:
        plan=workflow_plan.CALIBRATED,
        refined=lambda w: [f"results/readings/refined/cell{c}.json" for c in range(len(readings_plan()))],
        src=P.sources("readings_refine.py"),
    output:
        workflow_plan.MORE,
    log:
        "results/logs/readings/refine_more.log",
    params:
        cfg=P.readings_cfg,
    script:
        "../scripts/readings_refine_more.py"


rule readings_refine2:
    input:
        plan=workflow_plan.CALIBRATED,
        more=workflow_plan.MORE,
        shards=lambda w: sorted(f for fs in readings_round2(int(w.c))["shards"].values() for f in fs),
        src=P.sources("readings_refine.py"),
    output:
        "results/readings/refined2/cell{c}.json",
    log:
        "results/logs/readings/refine2_{c}.log",
    benchmark:
        "results/benchmarks/readings/refine2_{c}.tsv"
    wildcard_constraints:
        c=r"\d+",
    params:
        cfg=P.readings_cfg,
        cell=lambda w: readings_round2(int(w.c))["cell"],
        shards=lambda w: readings_round2(int(w.c))["shards"],
    script:
        "../scripts/readings_refine.py"


rule coarse_step:
    """The coarse-step family against dt (replicate.coarse_step; issue 36): not in all_figures, an input of
    the readings search's record."""
    input:
        compiled="results/.kernels_compiled",
        src=P.study_src("coarse_step.py", "coarse_step"),
    output:
        metrics="results/readings/coarse_step.json",
        png="results/figures/coarse_step.png",
        pdf="results/figures/coarse_step.pdf",
    log:
        "results/logs/readings/coarse_step.log",
    benchmark:
        "results/benchmarks/readings/coarse_step.tsv"
    threads: 2  # the (reading, dt) pairs in two processes: the same numbers with one (replicate.coarse_step)
    params:
        # what the scan reads of the config (replicate.coarse_step.Scan.from_config): a change reruns it
        cfg=P.coarse_step_config(),
    script:
        "../scripts/coarse_step.py"


rule record_check:
    """The build's own check of the committed readings record (replicate.records.verify.check; issue 50): where
    it is stale only because the code or config.yaml changed, rerun part of the search (~6 min on 2 cores) and,
    where identical, let the article take it for this checkout, with nothing to commit.  An input of the
    article; quick where the record is fresh, the configuration is not config.yaml's or the tree is dirty."""
    input:
        record=str(P.base / "workflow" / "records" / "readings.json"),
        src=workflow_plan.record_build_files(),
    output:
        "results/readings/record_check.json",
    log:
        "results/logs/readings/record_check.log",
    benchmark:
        "results/benchmarks/readings/record_check.tsv"
    threads: 2  # the reruns' own snakemake, in a worktree, on this many cores
    resources:
        runtime=30,  # minutes, for a cluster: the reruns took 4-6 min on 2 cores (docs/performance.md)
    params:
        cfg=P.cfg,  # the whole configuration: the record's family part is fingerprinted by all of it
        # what the check's outcome depends on beyond its inputs' contents: a commit of the same files reruns it
        state=lambda w: P.record_state(),
    script:
        "../scripts/record_check.py"


rule readings:
    input:
        coarse_step="results/readings/coarse_step.json",
        screens=P.readings_screens(final=True),
        plan=workflow_plan.CALIBRATED,
        refined=lambda w: readings_refined(),
        src=P.study_src("readings.py", "readings"),
    output:
        csv="results/readings/table.csv",
        refined="results/readings/refined.csv",
        summary="results/readings/summary.md",
        best="results/readings/best_reading.yaml",
        record="results/readings/record.json",
        png="results/figures/readings.png",
        pdf="results/figures/readings.pdf",
    log:
        "results/logs/readings/summary.log",
    benchmark:
        "results/benchmarks/readings/summary.tsv"
    params:
        cfg=dict(P.readings_cfg, coarse_step=P.cfg["coarse_step"]),  # (the record's config hash covers the scan's)
        benchmarks="results/benchmarks/readings",
    script:
        "../scripts/readings.py"
