# Regression: the MI + ErrP baseline of Table IX with oracle twins, five subjects x 6 trials.
extends: ../rakshit2020_mi_errp_oracle.yaml
name: regression_closed_loop_mi_errp_oracle
subjects:
  count: 5
task:
  trials: 6
