# issue 12 item 4: frames over the memory budget
# expect: run 'square_pe13' (from experiments.square_pe13)
# expect: one shard's frames would take 14.9 GiB
# expect: allowed: at most 4 GiB
experiments:
  square_pe13: {shard_duration_s: 2.0e+6, record_interval_s: 0.005}
