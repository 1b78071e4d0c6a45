"""replicate: the self-propelled-rod (SPR) model of Kapadia & Kudrolli, re-built figure by figure."""
__version__ = "0.1.0"

import sys as _sys

if "snakemake" in _sys.modules:  # a job's script: tied to its Snakemake from its first line (replicate.lifeline)
    from . import lifeline as _lifeline

    if _lifeline.snakemake_job():
        _lifeline.hold()
