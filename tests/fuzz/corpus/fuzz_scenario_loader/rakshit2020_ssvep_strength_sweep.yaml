# How strong must the simulated SSVEP be for the SSVEP decoder of Rakshit 2020 (Section III.B) to
# reach the paper's Table V (95.9 %)? The offline evaluation of rakshit2020_decoders.yaml, SSVEP
# only, with the population's SSVEP amplitude (mean, SD and range of ssvep_amplitude_uv, default
# 5 uV at 10 Hz) scaled by 1 to 4; the reference method (CCA + LDA) runs beside it.
#   bcisim sweep scenarios/rakshit2020_ssvep_strength_sweep.yaml --out results/ssvep_strength [-j 2]
# sweep.csv: ssvep.ca, ssvep.kappa, ... per factor (issue 4's note: 52.5 / 81.5 / 92.3 / 96.9 %).
# The same for the P300 or the MI decoder:
#   --grid subjects.population_scale.p300_amplitude_uv=1,2,3,4 --set 'evaluation.decoders=[p300]' --metrics p300
#   --grid subjects.population_scale.erd_mu_depth=0.5,1,1.5 --set 'evaluation.decoders=[mi]' --metrics mi
extends: rakshit2020_decoders.yaml
name: rakshit2020_ssvep_strength_sweep
description: Rakshit 2020 SSVEP decoder (and CCA + LDA) against the simulated SSVEP amplitude.
evaluation:
  decoders: [ssvep]
  k_folds: 0
  compare_classifiers: false
sweep:
  grid: ["subjects.population_scale.ssvep_amplitude_uv=1,2,3,4"]
  metrics: [ssvep]
