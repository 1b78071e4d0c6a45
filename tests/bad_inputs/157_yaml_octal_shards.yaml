# issue 27, item 11: YAML 1.1 reads 010 as 8 (octal)
# expect: 157_yaml_octal_shards.yaml, line 5
# expect: '010' is read by YAML 1.1 as a base-60 or octal number
experiments:
  square_pe13: {n_shards: 010}
