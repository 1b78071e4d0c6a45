# replicate: every simulation figure of Kapadia & Kudrolli as a build target.
#
# Path grammar (one place):
#   results/sim/{key}/shard{shard}.npz, spec.json  simulate_rod      (numba SPR kernel; key: run name + hash of
#                                                  what its shards depend on, shared by every scenario)
#   results/analysis/{akey}.npz                   analyse_experiment (observables, corner stays; key: run + analysis)
#   {root}/metrics/{target}.json                  measure_target     (fits, uncertainties)
#   {root}/plotdata/{target}.npz                  measure_target     (what the figure draws)
#   {root}/figures/{target}.{png,pdf}             plot_target
#   {root}/movies/{movie}.{mp4,png,json}          render_movies      (movies S4-S6 from the movies target's frames)
#   {root}/scorecard.{csv,md}                     scorecard (every claim of workflow/paper_values.yaml)
#   {root}/reports/{section}.{ipynb,html}         report_section (papermill + nbconvert of notebooks/)
#   {root}/reports/index.html                     report_index
#   {root}/logs/..., {root}/benchmarks/...        mirror the outputs
# {root}: results (the default reading, or config.yaml + --configfile in place) or
# results/scenarios/{scenario} (a named reading: --config scenario=NAME, or declared under scenarios:)


include: "workflow/rules/package.smk"


configfile: "config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/inputs.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/movies.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/readings.smk"


# Which rule makes a file is declared, not left to Snakemake's tie-break for rules no ruleorder names
# ("prefer rule without wildcards"): every rule that lists its files one by one (a batch) ranks above
# each rule with wildcards that could make one of them (replicate.workflow_plan.rule_orders).
for _clause in workflow_plan.rule_orders(list(workflow.rules)):
    workflow.ruleorder(*_clause)


# Every run is planned (the readings search's too): a shard that cannot be trusted (truncated, arrays
# missing, written for other physics than its run's planned spec: simio.shard_damage) is named and its
# mtime set to 1970, older than its inputs, so that this run rebuilds it and everything built from it.
# (Its mtime alone would make Snakemake trust it; removing it would not do: Snakemake does not rebuild a
# missing intermediate file whose dependants are up to date.)
if workflow.is_main_process:
    for _path, _why in P.damaged_shards():
        logger.warning(f"damaged shard {_path} ({_why}): marked out of date, it will be rebuilt")
        os.utime(_path, (0, 0))


# every figure, the scorecard and the reports of the active root: results/, or with
# --config scenario=NAME results/scenarios/NAME/ (the sensitivity study is results/'s only)
rule all_figures:
    default_target: True
    input:
        [P.target_outputs(t) for t in P.figure_targets],
        f"{P.active}/scorecard.csv",
        f"{P.active}/scorecard.md",
        f"{P.active}/reports/index.html",
        f"{P.active}/reports/article.html",
        f"{P.active}/reports/article.pdf",
        ["results/sensitivity/ranking.md"] if P.active == P.default_root else [],


# one rule per figure target, named after it (snakemake fig9; under --config scenario=NAME, that
# scenario's fig9), from the registry
for _target in P.targets:

    rule:
        name:
            _target
        input:
            P.target_outputs(_target),
