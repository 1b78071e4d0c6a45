# replicate: every simulation figure of Kapadia & Kudrolli as a build target.
#
# Path grammar (one place):
#   results/sim/{experiment}/shard{shard}.npz      simulate_rod      (numba SPR kernel)
#   results/analysis/{experiment}.npz             analyse_experiment (observables, corner stays)
#   results/metrics/{target}.json                 measure_target     (fits, uncertainties)
#   results/plotdata/{target}.npz                 measure_target     (what the figure draws)
#   results/figures/{target}.{png,pdf}            plot_target
#   results/movies/{movie}.{mp4,png,json}         render_movies      (movies S4-S6 from the movies target's frames)
#   results/scorecard.{csv,md}                    scorecard (every claim of workflow/paper_values.yaml)
#   results/reports/{section}.{ipynb,html}        report_section (papermill + nbconvert of notebooks/)
#   results/reports/index.html                    report_index
#   results/logs/..., results/benchmarks/...      mirror the outputs


include: "workflow/rules/package.smk"


configfile: "config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/movies.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/readings.smk"


rule all_figures:
    default_target: True
    input:
        [target_outputs(t) for t in TARGETS],
        "results/scorecard.csv",
        "results/scorecard.md",
        "results/reports/index.html",
        "results/sensitivity/ranking.md",


# one rule per figure target, named after it (snakemake fig9), from the registry
for _target in TARGETS:

    rule:
        name:
            _target
        input:
            target_outputs(_target),
