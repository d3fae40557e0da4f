# Offline evaluation of the three decoders of Rakshit, Konar, Nagar 2020 (Section III) on the
# simulated calibration sessions of ten subjects (the session of rakshit2020_calibration.yaml),
# as in Section V.E-VI: 7 instances per subject (blocks of repetitions), 6 for training and 1 for
# testing, rotated; also 10-fold cross-validation. Prints Tables IV, V, XIV-XVI and VIII.
extends: rakshit2020_calibration.yaml
name: rakshit2020_decoders
description: >-
  Rakshit 2020 decoders (SSVEP: AR spectra + PSO + 3-stage linear SVM; MI: MPCSP + 2-stage RBF
  SVM; P300: AAR(6) + PSO + linear SVM), evaluated offline on ten simulated subjects.
experiment: rakshit2020/decoders

decoders:
  ssvep:
    ar_order: 24            # not given by the paper
    features: 60            # PSO keeps 60 of 198 per stage (eq. 8 alone would keep 1; 20 gave 46.7 %, 60 50.9 %)
    classifier: linear_svm  # Section III.B.4
    processing_time: 0.091  # s, Table V
  mi:
    variant: mpcsp          # Appendix A; Table IV's best
    csp_pairs: 2
    analysis_window: 0.2    # s, Section V.C: the last 0.2 s of the 1 s window
    classifier: svc         # RBF SVM, Section III.C.3
    processing_time: 0.422  # s, Table V
    screening_z: 3          # eq. (1): training traces within 3 SD of their class average at every sample
  p300:
    features: 20            # PSO keeps 20 of 120
    classifier: linear_svm  # Section III.D.4
    processing_time: 0.108  # s, Table V
  pso:
    particles: 30
    iterations: 100
    inertia: 0.729          # Section III.B.3
    self_confidence: 2.0
    swarm_confidence: 2.0
    delta: 1.0e-6           # eq. (8)

evaluation:
  decoders: [ssvep, mi, p300]
  instances: 7              # Section V.E
  k_folds: 10
  compare_classifiers: true # Tables XIV-XVI, Friedman (Table VIII)
  compare_csp: true         # Table IV
  compare_reference: true   # CCA + LDA, CSP + LDA, ERP waveform + LDA: not the paper's, they gauge the signal
