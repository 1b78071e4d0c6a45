model:
  dt_s: -1
