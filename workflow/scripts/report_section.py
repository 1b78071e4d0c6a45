"""Thin adapter: a section's notebook (jupytext text) -> executed notebook (papermill) -> HTML without
the code (nbconvert), in one process (one interpreter start instead of three); the executed notebook
and the page are written atomically (papermill writes its output while it runs: into a temporary
file here, renamed when the run has finished)."""
import os

import jupytext
import nbformat
import papermill
from nbconvert import HTMLExporter

from replicate import simio

out_ipynb, out_html = snakemake.output.ipynb, snakemake.output.html
with open(snakemake.log[0], "w") as log:
    nb = jupytext.read(snakemake.input.notebook)
    src = f"{out_ipynb}.src.ipynb"
    nbformat.write(nb, src)
    try:
        simio.atomic_write(out_ipynb, lambda tmp: papermill.execute_notebook(
            src, tmp, parameters={"results_dir": snakemake.params.root, "targets": snakemake.params.targets},
            cwd=os.path.dirname(os.path.abspath(out_ipynb)), progress_bar=False, stdout_file=log, stderr_file=log))
    finally:
        os.remove(src)
    exporter = HTMLExporter(exclude_input=True, exclude_input_prompt=True, exclude_output_prompt=True)
    body, _ = exporter.from_notebook_node(
        nbformat.read(out_ipynb, as_version=4), resources={"metadata": {"name": snakemake.wildcards.section}}
    )  # the page title
    simio.save_text(out_html, body)
    print(f"{snakemake.wildcards.section}: {out_ipynb}, {out_html}", file=log)
