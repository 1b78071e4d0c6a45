"""Thin adapter: a scenario's differences from config.yaml -> its folder's overrides.yaml (issue 52)."""
import yaml

from replicate import simio

head = (f"# what this scenario folder was built from ({snakemake.params.layers}): the config keys that differ from\n"
        "# config.yaml.  Build it again: snakemake --cores 2 all_figures --configfile <this file> --config "
        "scenario=<its name>\n")
simio.save_text(snakemake.output[0], head + yaml.safe_dump(dict(snakemake.params.overrides), sort_keys=True))
with open(snakemake.log[0], "w") as log:
    print(f"wrote {snakemake.output[0]}: {len(snakemake.params.overrides)} sections differ from config.yaml", file=log)
