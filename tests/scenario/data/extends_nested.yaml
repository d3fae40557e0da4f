name: t
experiment: plant_step
plant:
  extends: base.yaml
