# issue 27, item 1: a YAML key read as a number is no chamber name
# expect: config key chambers.40: got 40
# expect: allowed: a name of 1-100 characters from [A-Za-z0-9_.-], not starting
chambers:
  40: {shape: square, size_mm: 40.0}
