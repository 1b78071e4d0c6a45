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
include: "workflow/rules/jobs.smk"
include: "workflow/rules/inputs.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/movies.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/readings.smk"


# every run is planned (the readings search's too): a damaged shard of any is rebuilt (inputs.smk)
if workflow.is_main_process:
    outdate_damaged_shards()


# every figure, the scorecard and the reports of the active root: results/, or with
# --config scenario=NAME results/scenarios/NAME/ (the sensitivity study is results/'s only)
rule all_figures:
    default_target: True
    input:
        [target_outputs(t) for t in FIGURE_TARGETS],
        f"{ACTIVE}/scorecard.csv",
        f"{ACTIVE}/scorecard.md",
        f"{ACTIVE}/reports/index.html",
        f"{ACTIVE}/reports/article.html",
        f"{ACTIVE}/reports/article.pdf",
        ["results/sensitivity/ranking.md"] if ACTIVE == DEFAULT_ROOT else [],


# one rule per figure target, named after it (snakemake fig9; under --config scenario=NAME, that
# scenario's fig9), from the registry
for _target in TARGETS:

    rule:
        name:
            _target
        input:
            target_outputs(_target),
