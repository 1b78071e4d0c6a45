"""Thin adapter: plot data and metrics of a target -> PNG and PDF with provenance metadata."""
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from replicate import drawings, plotting, simio  # noqa: E402

plt.style.use(os.path.join(os.path.dirname(__file__), "matplotlibrc"))
target = snakemake.wildcards.target
data = simio.load_npz(snakemake.input.plotdata)
with open(snakemake.input.metrics) as fh:
    metrics = json.load(fh)
fig = drawings.draw(target, data, metrics, snakemake.params.part)
plotting.mark_scenario(fig, plotting.scenario_of(snakemake.output.png))  # a scenario's figure says so
plotting.save(fig, snakemake.output.png, snakemake.output.pdf, target, metrics)
with open(snakemake.log[0], "w") as log:
    print(f"{target}: wrote {snakemake.output.png}, {snakemake.output.pdf}", file=log)
