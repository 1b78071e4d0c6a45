"""Thin adapter: the scorecard, every target's metrics (and the readings search's summary, where
built) -> the replication article, Markdown and HTML (replicate.article)."""
from replicate import article, simio

p = snakemake.params
ctx = article.context(p.root, p.cfg, p.targets, p.readings_summary or None)
md = article.render(ctx)
simio.save_text(snakemake.output.md, md)
simio.save_text(snakemake.output.html, article.html_page(md))
