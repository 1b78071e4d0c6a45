# issue 27, item 11: a key given twice deep inside an experiment
# expect: 155_yaml_duplicate_nested.yaml, line 7
# expect: the key 'Pe' is given twice in one mapping (first on line 6)
experiments:
  square_pe13:
    Pe: 13.0
    Pe: 20.0
