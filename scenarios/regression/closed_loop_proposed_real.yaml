# Regression: the proposed scheme with the paper's real decoders, each calibrated on its
# subject's simulated calibration session (shortened to 20 repetitions), three subjects x 3 trials.
extends: ../rakshit2020_proposed.yaml
name: regression_closed_loop_proposed_real
subjects:
  count: 3
task:
  trials: 3
calibration:
  repetitions: 20
