# issue 27, item 1: a named alternative of a choice becomes part of run names
# expect: config key choices.dt_s.values: got 'a/b'
# expect: allowed: a name of 1-64 characters from [A-Za-z0-9_.-], not starting
choices:
  dt_s: {values: {"a/b": 0.01}}
