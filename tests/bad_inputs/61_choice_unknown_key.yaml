# issue 23: an open choice must set a key of the model or analysis section
# expect: config key choices.mystery.key: got 'model.no_such_key'
# expect: allowed: a config key of the schema
choices:
  mystery: {key: model.no_such_key, what: nothing, paper: silent, needs: runs, values: [1.0]}
