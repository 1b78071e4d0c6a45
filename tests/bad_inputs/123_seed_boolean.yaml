# YAML's true is no seed (a bool is not an integer here)
# expect: config key seed: got True
# expect: allowed: a value of type integer
seed: true
