# Paper 3's offline training evaluation (Section 4.1, Table 2): the three training sessions of
# bhattacharyya_synth.yaml for each of thirteen subjects, the decoder of Section 3.3 (CAR,
# elliptic band-pass 8-25 Hz of order 14, db4 to level 4, percentage energy of D3 and D4 of C3
# and C4, a two-level one-versus-rest tree) with Table 2's six classifiers, 10-fold
# cross-validation over trials, and the Friedman test of eq. (14).
#   bcisim evaluate scenarios/bhattacharyya_offline.yaml
name: bhattacharyya_offline
description: >-
  Bhattacharyya et al. Table 2: six-class MI accuracy of NB, SVM, RBF-SVM, MLP-SVM, kNN and LDA
  in a one-versus-rest tree on db4 D3/D4 energies of C3/C4, thirteen simulated subjects.
experiment: bhattacharyya/offline
seed: 1

eeg:
  sampling_rate: 250
  channels: [Fp1, Fp2, F8, F4, Fz, F3, F7, T8, C4, Cz, C3, P7, P8, P4, Pz, P3, T7, O2, O1]
  line_frequency: 50
  reference: left_ear

subjects:
  count: 13

protocol:
  sessions: 3
  trials_per_session: 60

decoder:
  channels: [C3, C4]
  low: 8
  high: 25
  filter: {order: 7}          # a 14th-order band-pass
  wavelet_order: 4
  levels: 4
  feature_levels: [3, 4]
  window: 0.5                 # 125 samples, as online

offline:
  classifiers: [gaussian_nb, svc_linear, svc, svc_sigmoid, knn, lda]
  folds: 10
  imagery_span: [0.5, 3.5]    # six windows of imagery per trial
  rest_span: [0.5, 2.0]       # three windows of the blank screen per trial: level 1 balanced
