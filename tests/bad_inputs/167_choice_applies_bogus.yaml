# issue 39, item 11: an applies value the key cannot take made the dimension apply nowhere, silently
# expect: config key choices.corner_normal.applies.model.wall_rule: got 'bogus'
# expect: allowed: one of 'excess', 'zero_normal'
choices:
  corner_normal: {applies: {model.wall_rule: bogus}}
