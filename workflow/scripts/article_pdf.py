"""Thin adapter: the article's Markdown -> its PDF (replicate.typeset, the typst wheel)."""
import sys
from pathlib import Path

from replicate import typeset

md = Path(snakemake.input.md).read_text()
try:
    # images are read relative to the Markdown's folder (reports/), inside the results root
    typeset.compile_pdf(md, snakemake.output.pdf, Path(snakemake.params.root).resolve(), "")
except ImportError as err:  # the HTML and Markdown article are another rule's: they stay
    sys.exit(f"article PDF not built: the typst wheel is missing ({err}); pip install -r requirements.txt "
             f"installs it.  The article is in {Path(snakemake.input.md).with_suffix('.html')}")
