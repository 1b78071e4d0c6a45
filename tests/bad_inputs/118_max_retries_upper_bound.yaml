# model.max_retries above 10000
# expect: config key model.max_retries: got 10001
# expect: allowed: a number <= 10000
model: {max_retries: 10001}
