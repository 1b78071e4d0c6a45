# issue 27, item 11: YAML 1.1 reads 012 as 10 (octal): refused
# expect: 76_yaml_octal.yaml, line 4
# expect: '012' is read by YAML 1.1 as a base-60 or octal number
seed: 012
