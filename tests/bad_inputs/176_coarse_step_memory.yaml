# issue 51: the scan had no memory budget (4096 rods passed)
# expect: config key coarse_step: got rods=4096
# expect: allowed: at most 2 GiB of frames per process
coarse_step: {rods: 4096, duration_s: 20000.0, dt_s: {low: 0.1, high: 4.0, steps: 20}}  # config.yaml's scan (tests/tiny.yaml's is a toy)
