# schema required
# expect: config key experiments.square_pe2
# expect: 'chamber' is a required property
# expect: allowed: a mapping with the keys ['chamber', 'Pe']
experiments:
  square_pe2: {Pe: 2.0}
