"""Thin adapter: the build's own check of the committed readings record (replicate.records.verify.check)."""
import os
import sys

from replicate.records import verify

with open(snakemake.log[0], "w") as log:  # the reruns' own snakemake writes here too (its file descriptors)
    sys.stdout.flush()
    os.dup2(log.fileno(), 1)
    os.dup2(log.fileno(), 2)
    verify.check(snakemake.params.cfg, snakemake.output[0], cores=snakemake.threads)
