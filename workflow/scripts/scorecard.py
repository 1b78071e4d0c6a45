"""Thin adapter: one root's metrics + workflow/paper_values.yaml -> {root}/scorecard.{csv,md}, with a
column per protocol (sensitivity points, results/ only) and per named scenario asked for."""
import json

from replicate import scorecard, simio


def load_metrics(paths):
    out = {}
    for path in paths:
        with open(path) as fh:
            m = json.load(fh)
        out[m["target"]] = m
    return out


metrics = load_metrics(snakemake.input.metrics)
protocols = {}
for path in snakemake.input.protocols:
    with open(path) as fh:
        pt = json.load(fh)
    protocols[pt["variant"].removeprefix("protocol_")] = pt["metrics"]
for name, paths in snakemake.params.scenarios.items():
    protocols[scorecard.scenario_column(name)] = load_metrics(paths)
claims = scorecard.load_claims(snakemake.input.claims)
rows = scorecard.scorecard(claims, metrics, protocols)
simio.save_text(snakemake.output.csv, scorecard.to_csv(rows))
beyond = scorecard.beyond_rows(claims.get("beyond"), metrics)
simio.save_text(
    snakemake.output.md,
    scorecard.to_markdown(rows, claims.get("context"), list(protocols), beyond, snakemake.params.reading),
)
with open(snakemake.log[0], "w") as log:
    print(scorecard.summary(rows), file=log)
