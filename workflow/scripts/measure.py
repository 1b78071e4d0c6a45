"""Thin adapter: analyses of a target's experiments -> metrics JSON and plot data."""
from replicate import simio, targets

p = snakemake.params.p
analyses = {}
for path in snakemake.input.analyses:
    name = path.rsplit("/", 1)[-1][: -len(".npz")]
    analyses[name] = simio.load_npz(path)
frames = [simio.rods(simio.load_npz(f))[0] for f in snakemake.input.get("frames", [])]  # the first rod of each run
metrics, plotdata = targets.measure(p["target"], p, analyses, frames)
simio.save_npz(snakemake.output.plotdata, **plotdata)
simio.save_json(snakemake.output.metrics, metrics)
with open(snakemake.log[0], "w") as log:
    print(f"{p['target']}: {len(metrics['metrics'])} metrics", file=log)
