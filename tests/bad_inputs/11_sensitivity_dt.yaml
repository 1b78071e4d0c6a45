# issue 12 item 2: the sensitivity study's runs are validated (its dt alternatives come from choices:)
# expect: (from sensitivity)
# expect: record_interval_s = 0.1 s
# expect: allowed: a whole multiple of its dt = 0.003 s
choices:
  dt_s: {values: [0.003]}
