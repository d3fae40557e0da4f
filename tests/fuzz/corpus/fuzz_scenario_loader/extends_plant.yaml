extends: rakshit2020_plant.yaml
name: variant
plant:
  gain: 2
