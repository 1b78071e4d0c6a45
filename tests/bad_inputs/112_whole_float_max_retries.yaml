# issue 27, item 6: a whole-number float where a count is asked for
# expect: config key model.max_retries: got 100.0
# expect: allowed: a value of type integer
model: {max_retries: 100.0}
