# issue 27, item 1: a chamber name is a path component of the polygon and movies targets
# expect: config key chambers.a/b: got 'a/b'
# expect: allowed: a name of 1-100 characters from [A-Za-z0-9_.-], not starting
chambers:
  a/b: {shape: square, size_mm: 40.0}
