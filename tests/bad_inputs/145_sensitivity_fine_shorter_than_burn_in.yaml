# a sensitivity run shorter than its burn-in
# expect: run 'sens_sample0.01_pe13' (from sensitivity): shard_duration_s = 10.0 s
# expect: allowed: longer than analysis.burn_in_s = 100.0 s
sensitivity: {fine_shard_duration_s: 10.0}
