"""Thin adapter: several analyses in one job (a simulation batch's runs, or one run under several
analysis choices for the sensitivity study: its shards read once)."""
from replicate import analysis

loaded: dict = {}
with open(snakemake.log[0], "w") as log:
    for spec, an, shards, out in zip(
        snakemake.params.specs, snakemake.params.analyses, snakemake.params.shards, snakemake.output
    ):
        if any(p not in loaded for p in shards):
            loaded.clear()  # the runs come one after the other: keep only the one being analysed
        print(analysis.analyse_files(spec, shards, an, out, loaded), file=log, flush=True)
