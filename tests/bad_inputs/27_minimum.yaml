# schema minimum
# expect: config key seed
# expect: got -1
# expect: allowed: a number >= 0
seed: -1
