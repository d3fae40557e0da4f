# The online meal of ha2021_meal.yaml with the detectors' oracle twins instead of the detectors:
# the meal cycle and the robot apart from decoding, the twins erring as Tables 1 and 2 report
# (EB 94.67 % and 0.11 false positives/min, SSVEP 83.33 %, EMG 97.33 % and 0.08/min).
extends: ha2021_meal.yaml
name: ha2021_meal_oracle
description: >-
  Ha 2021 online meal with the oracle twins of the three detectors (Tables 1, 2 accuracies and
  false positive rates).

online:
  source: oracle
  blink_oracle: {accuracy: 0.9467, false_positives: 0.11, latency: 0.1}
  ssvep_oracle: {accuracy: 0.8333, latency: 0.1}
  emg_oracle: {accuracy: 0.9733, false_positives: 0.08, latency: 0.1}
