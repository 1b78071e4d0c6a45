# schema enum
# expect: config key model.sliding
# expect: got 'bounce'
# expect: allowed: one of 'slide_excess', 'slide_all', 'project'
model:
  sliding: bounce
