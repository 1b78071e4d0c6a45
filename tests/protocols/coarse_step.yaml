# A scenario that cannot build every figure (tests/test_scenarios.py): a 4-s step cannot tile the
# figures' 0.1-s frames.  (The first readings search's answer had this step: protocols/withdrawn/.)
model:
  dt_s: 4.0
analysis:
  sample_interval_s: 4.0      # a whole number of steps (the sensitivity study's runs record every dt)
