# The realism report: the simulated brain (eeg_synth's default, literature-based population) under
# the protocols of public real-data studies, with the field's standard decoders evaluated as the
# studies evaluated theirs, beside the published figures (engine/run/realism):
#   kalunga2016_ssvep   LED SSVEP 13/17/21 Hz, 8 parieto-occipital electrodes, CCA / FBCCA
#                       accuracy at 1-4 s windows (Kalunga et al. 2016: CCA 87.5 % at 4 s)
#   ha2021_ssvep        five LEDs 7.4-13.7 Hz on O1/Oz/O2, 3 and 4 s windows (Ha 2021 Table 1)
#   bnci2014_001_mi     left vs right hand imagery as BCI Competition IV 2a, MOABB's within-session
#                       ROC-AUC of CSP + LDA, MDM, tangent space + LR
#   bnci2014_009_p300   P300 speller as BNCI2014-009, MOABB's within-session ROC-AUC of xDAWN + LDA
# Ten subjects, each benchmark its own session per subject. The signal is judged by these figures:
# a change of eeg_synth's population may only move toward values the literature gives.
name: realism
description: >-
  The simulated brain under four public real-data protocols (LED SSVEP of Kalunga 2016 and Ha
  2021, BNCI2014-001 motor imagery, BNCI2014-009 P300) beside the published real-data figures.
experiment: realism/benchmarks
seed: 1

subjects:
  count: 10

realism:
  kalunga2016_ssvep: {trials_per_class: 8, windows: [1, 2, 3, 4], window_start: 0.5}
  ha2021_ssvep: {trials_per_class: 6, windows: [3, 4], window_start: 0.5}
  bnci2014_001_mi: {trials_per_class: 72, folds: 5}
  bnci2014_009_p300: {symbols: 12, sequences: 8, folds: 5}
