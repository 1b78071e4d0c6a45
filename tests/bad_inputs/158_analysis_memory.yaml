# issue 27, item 5: 8 shards x 4096 lanes passed the 4 GiB per-shard budget, but the analysis reads all shards at once
# expect: run 'square_pe13' (from experiments.square_pe13): its 8 shards' frames, which its analysis reads at once, would take 12.2 GiB
# expect: allowed: at most 8 GiB
experiments:
  square_pe13: {n_shards: 8, lanes: 4096, shard_duration_s: 10000.0, record_interval_s: 1.0}
