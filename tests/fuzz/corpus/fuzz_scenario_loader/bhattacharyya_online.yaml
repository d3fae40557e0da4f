# Paper 3's online experiment (Section 4.2, Table 3) as a closed loop: thirteen simulated subjects,
# each decoder (NB in the two-level tree, Table 2's best) calibrated on the subject's three
# simulated training sessions, then 20 runs: a target drawn from (30, 30), (30, 60), (60, 60),
# (60, 90), (90, 90) deg, the arm at rest at Fig. 5's (20, 25); the person imagines one 10 deg step
# towards the target (Table 1; phi first, as Fig. 5); every 500 ms the decoder decides on the last
# 125 samples and the planner plans that segment (DE, Section 2); a run stops at the target or
# after 120 s.
#   bcisim run scenarios/bhattacharyya_online.yaml
name: bhattacharyya_online
description: >-
  Bhattacharyya et al. Table 3: successful hits, deviation, time to each of the five targets and
  energy per run, the six-class decoder (NB tree) steering the energy-optimal planner.
experiment: bhattacharyya/online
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
  classifier: gaussian_nb     # Section 4.1: NB is chosen for the online experiment

online:
  target_theta: [30, 30, 60, 60, 90]
  target_phi: [30, 60, 60, 90, 90]
  start: [20, 25]
  runs_per_subject: 20
  step: 10
  tolerance: 5
  max_duration: 120
  decoder: tree
  optimizer: de
