# issue 12 item 11: an infinite analysis length (was analysis.block_s, the bootstrap block, which the
# rule of replicate.fits.units replaced: the block length is measured, not configured)
# expect: config key analysis.tau_split_s
# expect: got inf
# expect: allowed: a finite number
analysis:
  tau_split_s: .inf
