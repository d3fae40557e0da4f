# Regression: the offline evaluation of the Rakshit 2020 decoders (Tables IV, V, VIII, XIV-XVI
# and the reference methods) on three subjects and 14 repetitions (7 instances of 2), with a
# smaller PSO swarm.
extends: ../rakshit2020_decoders.yaml
name: regression_decoders
subjects:
  count: 3
calibration:
  repetitions: 14
decoders:
  pso:
    particles: 10
    iterations: 20
evaluation:
  k_folds: 0
