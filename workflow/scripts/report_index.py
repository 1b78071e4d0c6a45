"""Thin adapter: results/reports/index.html linking every report, figure and the scorecard."""
from replicate import reports, simio

simio.save_text(snakemake.output[0], reports.index_html(snakemake.params.sections, snakemake.input.scorecard))
with open(snakemake.log[0], "w") as log:
    print("index written", file=log)
