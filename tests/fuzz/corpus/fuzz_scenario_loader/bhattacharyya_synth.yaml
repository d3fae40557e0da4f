# The training sessions of Bhattacharyya, Konar, Tibarewala (Section 3.2, Fig. 3) recorded from
# thirteen simulated subjects, as EDF+ with annotations (one file per session): per trial a blank
# screen 2 s, a fixation cross at 2 s, from 3 s the instruction and imagery of one of six
# movements (left/right finger, elbow, shoulder) for 4 s (our choice: the paper gives no length);
# 60 trials a session, three sessions. 19 channels at 250 Hz, left-ear reference (NeuroWin).
name: bhattacharyya_synth
description: >-
  Bhattacharyya et al. training sessions (six-class motor imagery) for thirteen simulated
  subjects, 19 channels at 250 Hz, three EDF+ recordings per subject.
experiment: bhattacharyya/synth
seed: 1

eeg:
  sampling_rate: 250          # Section 3.2
  # Section 3.2's list in the paper's order; T4, T5, T6, T3 are written with their 10-10 names
  # T8, P7, P8, T7.
  channels: [Fp1, Fp2, F8, F4, Fz, F3, F7, T8, C4, Cz, C3, P7, P8, P4, Pz, P3, T7, O2, O1]
  line_frequency: 50          # India; the amplifier's 50 Hz notch is not modelled (CAR and 8-25 Hz remove it)
  reference: left_ear         # "The left ear ... is selected as the point for reference"

subjects:
  count: 13                   # six females and seven males (Section 3.2)

protocol:
  sessions: 3
  trials_per_session: 60
  blank: 2.0
  fixation: 1.0
  imagery: 4.0
