"""Thin adapter: analyses (and frames) of a target's runs -> metrics JSON and plot data."""
from replicate import figures, simio

p = snakemake.params.p
analyses = {e: simio.load_npz(path) for e, path in zip(p["analysed"], snakemake.input.analyses)}
frames = {e: simio.rods(simio.load_npz(path))[0] for e, path in zip(p["framed"], snakemake.input.get("frames", []))}  # first rod of each run
metrics, plotdata = figures.measure(p["target"], p, analyses, frames)
simio.save_npz(snakemake.output.plotdata, **plotdata)
simio.save_json(snakemake.output.metrics, metrics)
with open(snakemake.log[0], "w") as log:
    print(f"{p['target']}: {len(metrics['metrics'])} metrics", file=log)
