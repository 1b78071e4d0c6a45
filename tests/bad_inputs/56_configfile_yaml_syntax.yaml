# issue 12 item 11: a YAML syntax error in a --configfile.  Snakemake loads it before the workflow runs and
# its message names neither file nor line (snakemake/common/configfile.py drops the YAMLError);
# `python -m replicate.checker FILE` names both (tests/test_config.py).  Refused, no traceback, no job.
# expect: Config file is not valid JSON or YAML
# expect: In case of YAML
# checker: 56_configfile_yaml_syntax.yaml, line 9, column 9: not valid YAML
model:
  dt_s: [0.01
analysis:
  d_c_mm: 2.0
