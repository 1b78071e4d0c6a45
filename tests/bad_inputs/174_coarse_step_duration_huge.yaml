# issue 51: coarse_step.duration_s = 1e300 was accepted and failed inside the job
# expect: config key coarse_step.duration_s: got 1e+300
# expect: allowed: a finite duration of at most 1e+06 s
coarse_step: {duration_s: 1.0e+300}
