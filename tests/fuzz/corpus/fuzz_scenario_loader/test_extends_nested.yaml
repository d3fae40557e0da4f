name: t
experiment: rakshit2020/plant_step
plant:
  extends: base.yaml
