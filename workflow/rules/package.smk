import os
import sys
from pathlib import Path

# This checkout's package, in this process and in every job: jobs are new Python processes that
# inherit the environment, and PYTHONPATH comes before site-packages, so a job imports this
# workflow's src/replicate even when the venv's editable install points at another checkout
# (with one venv and two clones, the second clone's jobs used to run the first clone's code).
_SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, _SRC)
# (set, not required: os.environ.update, so that the linter does not ask for an `envvars:` assertion)
os.environ.update(PYTHONPATH=os.pathsep.join([_SRC] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p and p != _SRC]))

from replicate import config as rconfig

# Snakemake's loader reports a YAML syntax error without file or line, and takes what YAML 1.1 reads
# silently (a key given twice, 1:40 as 100, 012 as 10): read config.yaml and every --configfile
# ourselves first, strictly (replicate.base.read_yaml; a syntax error in a --configfile is met by
# Snakemake before this file runs: `python -m replicate.checker FILE` names its line).
for _f in dict.fromkeys(["config.yaml"] + [str(f) for f in workflow.configfiles]):
    if Path(_f).is_file():
        try:
            rconfig.read_yaml(_f)
        except rconfig.ConfigError as err:
            raise WorkflowError(str(err)) from None
