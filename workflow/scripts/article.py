"""Thin adapter: the scorecard, every target's metrics, the sensitivity study and the readings
search's record -> the replication article, Markdown and HTML, and the questions for the authors
(replicate.article; the PDF: workflow/scripts/article_pdf.py)."""
from replicate import article, simio

p = snakemake.params
ctx = article.context(p.root, p.cfg, p.targets, with_readings=p.with_readings)
md = article.render(ctx)
simio.save_text(snakemake.output.md, md)
simio.save_text(snakemake.output.html, article.html_page(md))
questions = article.render(ctx, article.QUESTIONS)  # the questions for the authors, a page of their own
simio.save_text(snakemake.output.questions_md, questions)
simio.save_text(snakemake.output.questions_html, article.html_page(questions, "questions for the authors"))
