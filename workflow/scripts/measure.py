"""Thin adapter: analyses (and frames) of a target's runs -> metrics JSON and plot data."""
from replicate import analysis, figures, plotdata, simio

#: the parts of the measurement's params, one Snakemake param each (analyse.smk's measure_target, issue 52)
PARTS = ("target", "target_config", "analysis", "model", "roles", "experiments", "analysed", "framed")
p = {k: snakemake.params[k] for k in PARTS}
analyses = {
    e: analysis.Analysis.load(path, p["experiments"][e], p["analysis"])
    for e, path in zip(p["analysed"], snakemake.input.analyses)
}
# the first rod of each run, or every rod where the figure asks for them (FRAMES_ALL_RODS)
all_rods = figures.figure(p["target"]).FRAMES_ALL_RODS
frames = {
    e: (lambda r: r if all_rods else r[0])(simio.rods(simio.load_npz(path)))
    for e, path in zip(p["framed"], snakemake.input.get("frames", []))
}
metrics, plot = figures.measure(p["target"], p, analyses, frames)
simio.save_npz(snakemake.output.plotdata, **plotdata.flatten(plot))  # read by the drawing's Plot
simio.save_json(snakemake.output.metrics, metrics)
with open(snakemake.log[0], "w") as log:
    print(f"{p['target']}: {len(metrics['metrics'])} metrics", file=log)
