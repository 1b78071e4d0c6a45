# a SeedSequence entropy is a non-negative integer
# expect: config key seed: got -1
# expect: allowed: a number >= 0
seed: -1
