# issue 12 item 11: infinite bootstrap block (a CI from too few clusters)
# expect: config key analysis.block_s
# expect: got inf
# expect: allowed: a finite number
analysis:
  block_s: .inf
