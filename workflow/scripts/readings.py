"""Thin adapter: every screened and refined reading -> tables, figure, summary (written by code,
replicate.readings.summary) and the best reading by calibration as a scenario overlay."""
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

from replicate import figures, plotting, provenance, readings, simio  # noqa: E402
from replicate.readings import rows, summary  # noqa: E402
from replicate.records import record  # noqa: E402

plt.style.use(os.path.join(os.path.dirname(__file__), "matplotlibrc"))
cfg = snakemake.params.cfg
rc = cfg["readings"]
calib, valid = readings.claims(rc)
screened = rows.load_rows(snakemake.input.screens, rows.Screened)
refined = rows.load_rows(snakemake.input.refined, rows.Refined)

simio.save_text(snakemake.output.csv, summary.screening_csv(cfg, screened, calib))
simio.save_text(snakemake.output.refined, summary.refined_csv(refined, valid))
text, best = summary.markdown(cfg, screened, refined)
rec = record.build(cfg, screened, refined)
rec["search"]["job_s"] = record.job_seconds(snakemake.params.benchmarks)  # the search's cost, from its benchmarks
rec["coarse_step"] = record.coarse_step_summary(json.load(open(snakemake.input.coarse_step)))
simio.save_text(snakemake.output.summary, text + record.realisation_markdown(rec))
simio.save_text(snakemake.output.record, json.dumps(record.seal(rec), indent=1, sort_keys=True) + "\n")  # sealed

fig = figures.STUDIES["readings"].drawer()(cfg, screened, refined)
meta = {
    "target": "readings",
    "git_commit": provenance.git_commit(),
    "config_hash": provenance.digest(cfg),
    "seed": cfg["seed"],
}
plotting.save(fig, snakemake.output.png, snakemake.output.pdf, "readings", meta)

head = [
    "# The readings search's best reading by calibration "
    "(pre-registered: lowest calibration sum of z^2 in screening 1);",
    "# results/readings/summary.md says how stable it is and which groups calibrate.  "
    "Written by snakemake --cores 2 readings.",
]
simio.save_text(
    snakemake.output.best,
    "\n".join(head) + "\n" + yaml.safe_dump(readings.as_protocol(cfg, best) if best else {}, sort_keys=True),
)
with open(snakemake.log[0], "w") as log:
    print(f"{len(screened)} screened, {len(refined)} refined", file=log)
