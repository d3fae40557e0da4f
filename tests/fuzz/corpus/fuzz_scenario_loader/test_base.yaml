# Base scenario for the extends tests.
name: base
description: the base scenario
seed: 7
experiment: rakshit2020/plant_step
plant:
  motor:
    torque_constant: 0.05
    armature_resistance: 1.5
  communication_step: 0.002
analysis:
  lambda: 0.25
