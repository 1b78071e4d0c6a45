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
# rods (readings_refine2, on both rounds' rods).  Runs planned by a checkpoint are registered when it
# has run: also at parse time, for the jobs of a cluster, once its output exists.
READINGS_CALIBRATED = "results/readings/calibrated.json"
# what the record_check rule reruns after (replicate.readings.record.build_files: the record's build fingerprint)
RECORD_BUILD_FILES = [str(f) for f in rrecord.build_files()]
READINGS_SHARDS = [readings_register({e: s for runs in g["runs"] for e, s in runs.items()}) for g in READINGS_GROUPS]
READINGS_TOPUP = "results/readings/topup.json"
READINGS_MORE = "results/readings/refine_more.json"
READINGS_GROUP = {g["name"]: g for g in READINGS_GROUPS}
READINGS_SCREENS = [f"results/readings/screen/{g['name']}.json" for g in READINGS_GROUPS]
READINGS_FINAL = [f"results/readings/screen/final/{g['name']}.json" for g in READINGS_GROUPS]
READINGS_SRC = sources("readings_refine.py")
READINGS_SCREEN_SRC = sources("readings_screen.py")


# a cluster job parses the workflow again: the runs its checkpoints planned (replicate.batching)
for _runs in batching.checkpoint_runs([(READINGS_TOPUP, "topup"), (READINGS_CALIBRATED, "plan"), (READINGS_MORE, "plan")]):
    readings_register(_runs)


for _i, _g in enumerate(READINGS_GROUPS):
    _files = READINGS_SHARDS[_i]
    _specs = {e: s for runs in _g["runs"] for e, s in runs.items()}

    rule:
        name:
            f"readings_simulate_{_g['name']}"
        input:
            compiled="results/.kernels_compiled",
            src=SIM_BATCH_SRC,
        output:
            [f for e in _specs for f in _files[e]],
        log:
            f"results/logs/readings/simulate_{_g['name']}.log",
        benchmark:
            f"results/benchmarks/readings/simulate_{_g['name']}.tsv"
        priority: 5
        resources:
            runtime=LAYOUT.readings_runtime[_g["name"]],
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
            src=READINGS_SCREEN_SRC,
        output:
            rows=READINGS_SCREENS[_i],
            stays=READINGS_SCREENS[_i].replace(".json", ".stays.npz"),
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
            cfg=READINGS_CFG,
            group=_g,
            shards=_files,
        script:
            "../scripts/readings_screen.py"


checkpoint readings_topup:
    """The cells with a reading above screening.max_rel_se and their top-up runs (replicate.readings.topup_plan)."""
    input:
        screens=READINGS_SCREENS,
        src=READINGS_SCREEN_SRC,
    output:
        READINGS_TOPUP,
    log:
        "results/logs/readings/topup.log",
    params:
        cfg=READINGS_CFG,
    script:
        "../scripts/readings_topup.py"


rule readings_rescreen:
    input:
        rows="results/readings/screen/{g}.json",
        stays="results/readings/screen/{g}.stays.npz",
        plan=READINGS_TOPUP,
        shards=lambda w: sorted(f for fs in readings_register({t["run"]: t["spec"] for t in readings_topups(w.g)}).values() for f in fs),
        src=READINGS_SCREEN_SRC,
    output:
        "results/readings/screen/final/{g}.json",
    log:
        "results/logs/readings/rescreen_{g}.log",
    benchmark:
        "results/benchmarks/readings/rescreen_{g}.tsv"
    wildcard_constraints:
        g="|".join(re.escape(g) for g in READINGS_GROUP),
    params:
        cfg=READINGS_CFG,
        group=lambda w: READINGS_GROUP[w.g],
        topups=lambda w: readings_topups(w.g),
        shards=lambda w: readings_register({t["run"]: t["spec"] for t in readings_topups(w.g)}),
    script:
        "../scripts/readings_rescreen.py"


checkpoint readings_calibrated:
    """Every reading calibrated in any screening, by cell: the refinement's plan (replicate.readings.refinement_plan)."""
    input:
        screens=READINGS_FINAL,
        src=READINGS_SRC,
    output:
        READINGS_CALIBRATED,
    log:
        "results/logs/readings/calibrated.log",
    params:
        cfg=READINGS_CFG,
    script:
        "../scripts/readings_calibrated.py"


rule readings_refine:
    input:
        plan=READINGS_CALIBRATED,
        shards=lambda w: sorted(f for fs in readings_register(readings_plan()[int(w.c)]["runs"]["specs"]).values() for f in fs),
        src=READINGS_SRC,
    output:
        "results/readings/refined/cell{c}.json",
    log:
        "results/logs/readings/refine{c}.log",
    benchmark:
        "results/benchmarks/readings/refine{c}.tsv"
    wildcard_constraints:
        c=r"\d+",
    params:
        cfg=READINGS_CFG,
        cell=lambda w: readings_plan()[int(w.c)],
        shards=lambda w: readings_register(readings_plan()[int(w.c)]["runs"]["specs"]),
    script:
        "../scripts/readings_refine.py"


checkpoint readings_refine_more:
    """The refined cells with an evaluation short of the statistics and their second round's runs (replicate.readings.refine_more_plan)."""
    input:
        plan=READINGS_CALIBRATED,
        refined=lambda w: [f"results/readings/refined/cell{c}.json" for c in range(len(readings_plan()))],
        src=READINGS_SRC,
    output:
        READINGS_MORE,
    log:
        "results/logs/readings/refine_more.log",
    params:
        cfg=READINGS_CFG,
    script:
        "../scripts/readings_refine_more.py"


rule readings_refine2:
    input:
        plan=READINGS_CALIBRATED,
        more=READINGS_MORE,
        shards=lambda w: sorted(f for fs in readings_round2(int(w.c))["shards"].values() for f in fs),
        src=READINGS_SRC,
    output:
        "results/readings/refined2/cell{c}.json",
    log:
        "results/logs/readings/refine2_{c}.log",
    benchmark:
        "results/benchmarks/readings/refine2_{c}.tsv"
    wildcard_constraints:
        c=r"\d+",
    params:
        cfg=READINGS_CFG,
        cell=lambda w: readings_round2(int(w.c))["cell"],
        shards=lambda w: readings_round2(int(w.c))["shards"],
    script:
        "../scripts/readings_refine.py"


rule coarse_step:
    """The coarse-step family against dt (replicate.coarse_step; issue 36): not in all_figures, an input of
    the readings search's record."""
    input:
        compiled="results/.kernels_compiled",
        src=sources("coarse_step.py", figures.STUDIES["coarse_step"].drawing_file()),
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
        cfg=rcoarse.Scan.config_part(CFG),
    script:
        "../scripts/coarse_step.py"


rule record_check:
    """The build's own check of the committed readings record (replicate.readings.verify.check; issue 50): where
    it is stale only because the code or config.yaml changed, rerun part of the search (~6 min on 2 cores) and,
    where identical, let the article take it for this checkout, with nothing to commit.  An input of the
    article; quick where the record is fresh, the configuration is not config.yaml's or the tree is dirty."""
    input:
        record=str(BASE / "workflow" / "records" / "readings.json"),
        src=RECORD_BUILD_FILES,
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
        cfg=CFG,  # the whole configuration: the record's family part is fingerprinted by all of it
        # what the check's outcome depends on beyond its inputs' contents: a commit of the same files reruns it
        state=lambda w: {"fingerprints": rrecord.fingerprints(CFG), "uncommitted": rrecord.uncommitted()},
    script:
        "../scripts/record_check.py"


rule readings:
    input:
        coarse_step="results/readings/coarse_step.json",
        screens=READINGS_FINAL,
        plan=READINGS_CALIBRATED,
        refined=lambda w: readings_refined(),
        src=sources("readings.py", figures.STUDIES["readings"].drawing_file()),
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
        cfg=dict(READINGS_CFG, coarse_step=CFG["coarse_step"]),  # (the record's config hash covers the scan's)
        benchmarks="results/benchmarks/readings",
    script:
        "../scripts/readings.py"
