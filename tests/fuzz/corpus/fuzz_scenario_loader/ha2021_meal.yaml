# The online meal of Ha 2021 (Section 3.2) with the real-time system of Section 2.2: 128 Hz, the
# five electrodes FPz, T7, O1, Oz, O2 (Section 2.2.1), 4 s windows sliding by 1 s (Section 2.2.2).
# Each subject's three detectors are calibrated on his simulated offline session (Section 2.1.2)
# recorded with this eeg section, then he eats: triple blink -> LEDs on -> SSVEP selection -> the
# grab arm fetches the food onto the spoon -> the spoon feeds -> chewing detected by EMG (three
# detections in a row, Section 4) -> 10 s without it and the spoon returns -> ready again.
extends: ha2021_synth.yaml
name: ha2021_meal
description: >-
  Ha 2021 online meal: five simulated subjects eat five meals each through the hybrid BCI (EB, EMSI
  SSVEP, chewing EMG) and the Caremeal-like robot (CVODE motors, ODE arms).
experiment: ha2021/meal

eeg:
  sampling_rate: 128          # Section 2.2.2
  channels: [FPz, T7, O1, Oz, O2]   # Section 2.2.1 (no Cz, no T8 in the real-time system)

detectors:
  ssvep:
    reference_channel: ""     # Cz is not recorded in real time
    high: 54
  emg:
    channels: [T7]            # the real-time system's only temporal electrode

plant:
  communication_step: 0.001

meal:
  meals: 5
  food_choice: random
  no_emg_end: 10              # Section 3.2 (5)
  emg_in_a_row: 3             # Section 4

online:
  window: 4                   # Section 2.2.2
  hop: 1
  source: real
