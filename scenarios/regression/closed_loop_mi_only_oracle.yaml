# Regression: the MI-only baseline of Table IX with the MI decoder's oracle twin, five subjects
# x 6 trials.
extends: ../rakshit2020_mi_only_oracle.yaml
name: regression_closed_loop_mi_only_oracle
subjects:
  count: 5
task:
  trials: 6
