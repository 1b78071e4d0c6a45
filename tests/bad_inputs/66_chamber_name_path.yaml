# issue 27, item 1: a chamber's name is a name too (the polygon and movies targets use it)
# expect: config key chambers.../x: got '../x'
# expect: allowed: a name of 1-100 characters from [A-Za-z0-9_.-]
chambers:
  ../x: {shape: square, size_mm: 40.0}
