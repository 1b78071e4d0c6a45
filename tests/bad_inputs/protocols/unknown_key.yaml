model:
  dt_ss: 0.001
