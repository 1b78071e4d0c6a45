# The workflow's plan (replicate.workflow_plan): every scenario validated and planned, the runs and
# analyses keyed, the jobs laid out and the captions written, once, before any rule is defined (a bad
# config is a clear error and no job runs).  The rule files read P's attributes and methods only: they
# hold no state of their own, and nothing changes P while the workflow is parsed (tests/test_workflow_plan.py).
import os
import sys
from pathlib import Path

from snakemake.logging import logger

from replicate import plan_cache, workflow_plan

# the command line's --config values are checked in the main process only (a job's parse has its own); every
# parse types the values inside a --config mapping as a --configfile would (replicate.config); a plan built
# from exactly these inputs before is read back (replicate.plan_cache)
try:
    P = plan_cache.load_or_build(
        config,
        workflow.basedir,
        sys.argv if workflow.is_main_process else (),
        workflow.config_settings.config_args or (),
    )
except workflow_plan.ConfigError as err:
    raise WorkflowError(str(err)) from None
if workflow.is_main_process:
    for _level, _message in P.notices:
        getattr(logger, _level)(_message)
