# issue 27, item 1: a chamber name of 101 characters (ENAMETOOLONG inside a job before)
# expect: got 'ccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccc'
# expect: allowed: a name of 1-100 characters from [A-Za-z0-9_.-]
chambers:
  ccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccc: {shape: square, size_mm: 40.0}
