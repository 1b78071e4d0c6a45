# issue 51: a duration of 20000.3 s was rounded to whole steps without a word
# expect: config key coarse_step.duration_s: got 20000.3
# expect: allowed: a whole number of seconds
coarse_step: {duration_s: 20000.3}
