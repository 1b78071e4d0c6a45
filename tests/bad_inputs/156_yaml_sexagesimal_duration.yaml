# issue 27, item 11: YAML 1.1 reads 1:00:00 as 3600 (base 60)
# expect: 156_yaml_sexagesimal_duration.yaml, line 5
# expect: '1:00:00' is read by YAML 1.1 as a base-60 or octal number
targets:
  fig7: {duration_s: 1:00:00}
