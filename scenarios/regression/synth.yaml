# Regression: the simulated EEG of the Rakshit 2020 calibration session (Section V.B) for two
# subjects and four repetitions, written as EDF+; metrics.json holds each recording's SHA-256,
# so any change of a sample or an annotation shows.
extends: ../rakshit2020_calibration.yaml
name: regression_synth
subjects:
  count: 2
calibration:
  repetitions: 4
