"""Thin adapter: the coarse-step family against dt (replicate.coarse_step) -> metrics and a figure."""
import json
import os

from replicate import coarse_step, figures, paper, plotting, provenance, simio

p = snakemake.params
rows = coarse_step.measure(p.rods, p.duration_s, p.resamples, p.seed, jobs=snakemake.threads)
metrics = coarse_step.as_metrics(rows)
bands = {q: (paper.value(c) - float(paper.entry(c)["tolerance"]), paper.value(c) + float(paper.entry(c)["tolerance"]))
         for q, c in (("tau13", "S_tau_pe13"), ("pe37", "S_pe_at_37s"))}
meta = {"target": "coarse_step", "git_commit": provenance.git_commit(), "config_hash": provenance.digest(p.cfg),
        "seed": p.seed}
out = dict(meta, readings=coarse_step.readings(), dts=list(coarse_step.DTS), Pe=list(coarse_step.PES),
           bands=bands, window=coarse_step.window(metrics, bands), metrics=metrics)
simio.save_text(snakemake.output.metrics, json.dumps(out, indent=1, sort_keys=True) + "\n")
plotting.pyplot().style.use(os.path.join(os.path.dirname(__file__), "matplotlibrc"))
fig = figures.STUDIES["coarse_step"].drawer()(metrics, out["readings"], out["dts"], p.v_r, p.l_r)
plotting.save(fig, snakemake.output.png, snakemake.output.pdf, "coarse_step", meta)
