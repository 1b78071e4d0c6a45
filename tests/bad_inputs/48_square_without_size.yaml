# semantic: a square needs a size
# expect: config key chambers.sq.size_mm: missing
# expect: allowed: a positive length (mm)
chambers:
  sq: {shape: square}
