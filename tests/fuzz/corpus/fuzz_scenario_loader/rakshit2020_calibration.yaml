# The training session of Rakshit, Konar, Nagar 2020, Section V.B, simulated for ten subjects:
# fixation, SSVEP on each of the 7, 10 and 12 Hz LEDs (Table II), left and right hand motor
# imagery (Table III), and a link crossing its target (P300) paired with one that does not,
# repeated 60 times. Recorded on the paper's nine electrodes (Section III) at 200 Hz (V.A).
# `bcisim synth` writes s<NN>/eeg.edf per subject and events.jsonl; scripts/plot.py calibration
# draws Figs. 7-9 from it.
name: rakshit2020_calibration
description: >-
  Rakshit 2020 calibration session (Section V.B), 60 repetitions, ten subjects, Fz C3 C4 Cz P3
  P4 Pz O1 O2 at 200 Hz, linked-ear reference, 50 Hz mains.
seed: 2020
experiment: rakshit2020/synth

eeg:
  sampling_rate: 200          # Hz (Section V.A: Nihon-Kohden at 200 Hz)
  channels: [Fz, C3, C4, Cz, P3, P4, Pz, O1, O2]   # Section III: the nine electrodes
  line_frequency: 50          # Hz (India)
  reference: linked_ears      # A1/A2 (Section V.A)
  amplifier_time_constant: 0.3  # s: the clinical low-frequency filter (0.53 Hz) of a Nihon Kohden EEG
  edf: true

subjects:
  count: 10                   # Section V.A: ten volunteers
  first: 0
  population_seed: 20200303

calibration:
  repetitions: 60             # "repeated for 60 times"
  ssvep_frequencies: [7, 10, 12]   # Table II
  fixation: 2                 # s; slide durations are not given in the paper
  gaze: 4                     # s
  motor_imagery: 4            # s
  crossing_slide: 2           # s, the 2 s P300 trial of Section III.D
  rest: 1                     # s
