# schema maximum of max_retries
# expect: config key model.max_retries
# expect: got 20000
# expect: allowed: a number <= 10000
model:
  max_retries: 20000
