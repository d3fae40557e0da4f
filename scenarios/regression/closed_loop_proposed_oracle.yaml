# Regression: the proposed scheme of Rakshit 2020 (SSVEP selection, MI direction, P300 reversal
# with eq. (11)'s decaying speed) with the decoders' oracle twins at Table V, on the ODE Jaco;
# five subjects x 6 trials (90 movements) of the 100 sessions of rakshit2020_proposed_oracle.yaml.
extends: ../rakshit2020_proposed_oracle.yaml
name: regression_closed_loop_proposed_oracle
subjects:
  count: 5
task:
  trials: 6
