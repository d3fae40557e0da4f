name: bad_base
experiment: rakshit2020/plant_step
analysis:
  lambda: -1
