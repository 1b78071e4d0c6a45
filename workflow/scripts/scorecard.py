"""Thin adapter: every target's metrics + workflow/paper_values.yaml -> results/scorecard.{csv,md}."""
import json

from replicate import scorecard, simio

metrics = {}
for path in snakemake.input.metrics:
    with open(path) as fh:
        m = json.load(fh)
    metrics[m["target"]] = m
protocols = {}
for path in snakemake.input.protocols:
    with open(path) as fh:
        pt = json.load(fh)
    protocols[pt["variant"].removeprefix("protocol_")] = pt["metrics"]
claims = scorecard.load_claims(snakemake.input.claims)
rows = scorecard.scorecard(claims, metrics, protocols)
simio.save_text(snakemake.output.csv, scorecard.to_csv(rows))
beyond = scorecard.beyond_rows(claims.get("beyond"), metrics)
simio.save_text(snakemake.output.md, scorecard.to_markdown(rows, claims.get("context"), list(protocols), beyond))
with open(snakemake.log[0], "w") as log:
    print(scorecard.summary(rows), file=log)
