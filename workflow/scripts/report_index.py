"""Thin adapter: {root}/reports/index.html linking every report, figure and the scorecard (and, on
results/'s page, the scenarios built)."""
from replicate import reports, simio

page = reports.index_html(
    snakemake.params.sections,
    snakemake.input.scorecard,
    snakemake.input.scorecard_csv,
    snakemake.params.captions,
    movies=[f for f in snakemake.input.movies if f.endswith(".json")],
    scenarios=snakemake.params.scenarios or None,
    article_md=snakemake.input.article,
)
simio.save_text(snakemake.output[0], page)
with open(snakemake.log[0], "w") as log:
    print("index written", file=log)
