# issue 27, item 11: a key given twice in one mapping (YAML keeps the last silently) is refused
# expect: 74_yaml_duplicate_key.yaml, line 6, column 3
# expect: the key 'd_c_mm' is given twice in one mapping (first on line 5)
analysis:
  d_c_mm: 2.5
  d_c_mm: 3.5
