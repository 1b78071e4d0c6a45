# issue 27, item 11: YAML 1.1 reads 1:40 as 100 (base 60): refused
# expect: 75_yaml_sexagesimal.yaml, line 5
# expect: '1:40' is read by YAML 1.1 as a base-60 or octal number
targets:
  fig6b: {duration_s: 1:40}
