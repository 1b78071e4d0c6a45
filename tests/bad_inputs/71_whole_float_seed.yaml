# issue 27, item 6: a whole-number float where an integer is asked for is refused (it broke the readings target)
# expect: config key seed: got 1.0
# expect: allowed: a value of type integer
seed: 1.0
