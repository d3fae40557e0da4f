name: bad_base
experiment: plant_step
analysis:
  lambda: -1
