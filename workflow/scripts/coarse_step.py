"""Thin adapter: the coarse-step family against dt (replicate.coarse_step) -> metrics and a figure."""
import json
import os

from replicate import coarse_step, figures, paper, plotting, provenance, simio

p = snakemake.params
scan = coarse_step.Scan.from_config(p.cfg)
rows = coarse_step.measure(scan, jobs=snakemake.threads)
metrics = coarse_step.as_metrics(scan, rows)
bands = {q: (paper.value(c) - float(paper.entry(c)["tolerance"]), paper.value(c) + float(paper.entry(c)["tolerance"]))
         for q, c in (("tau13", "S_tau_pe13"), ("pe37", "S_pe_at_37s"))}
meta = {"target": "coarse_step", "git_commit": provenance.git_commit(), "config_hash": provenance.digest(p.cfg),
        "seed": scan.seed}
out = dict(meta, readings=coarse_step.readings(scan), dts=list(scan.dts), Pe=list(scan.pes), bands=bands,
           window=coarse_step.window(scan, metrics, bands), metrics=metrics, design=coarse_step.design(scan))
simio.save_text(snakemake.output.metrics, json.dumps(out, indent=1, sort_keys=True) + "\n")
plotting.pyplot().style.use(os.path.join(os.path.dirname(__file__), "matplotlibrc"))
fig = figures.STUDIES["coarse_step"].drawer()(out, scan.model["v_r_mm_s"], scan.model["l_r_mm"])
plotting.save(fig, snakemake.output.png, snakemake.output.pdf, "coarse_step", meta)
