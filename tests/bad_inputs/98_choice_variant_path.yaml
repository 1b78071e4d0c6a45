# issue 27, item 1 (found by tests/test_config_properties.py): a choice's variant prefix becomes part of run names
# expect: config key choices.wall_rule.variant: got '../xzero_normal'
# expect: allowed: a name of 1-64 characters from [A-Za-z0-9_.-], not starting
choices:
  wall_rule: {variant: ../x}
