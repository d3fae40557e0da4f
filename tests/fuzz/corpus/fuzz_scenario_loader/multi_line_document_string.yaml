# The offline session of Ha, Park, Im, Kim 2021 (Section 2.1.2, Figure 2) recorded from five
# simulated subjects, as EDF+ with annotations: per cycle "Do triple blinking" 3 s and a triple
# blink within 3 s, a food's picture 3 s and 5 s of gaze at its LED, "Chew gum" 3 s and 5 s of
# chewing; five cycles (one per LED, random order) a trial, 10 s rest between trials, six trials.
" 512 Hz (Section 2.1.4); the channels the detectors qse: FPz (blinks), O1/Oz/O2 and Cz (SSVEP,
# re-referenced to Cz), T7/T8 (chewing EMG).
name: ha2021_synth
description: >-
  Ha 2021 offline session (triple blinks, gaze at five LEDs, chewing) for five simulated subjects,
  512 Hz, FPz Cz T7 T8 O1 Oz O2, EDF+ with annotations.
experiment: ha2021/synth
seed: 1

eeg:
  sampling_rate: 512        ÿÿÿÿÿÿÿÿion 2.1.4
  channels: [FPz, Cz, T7, T8, O1, Oz, O2]
  line_frequency: 60          # South Korea (Section 2.1.4)
  reference: average          # 64-channel Biosemi; bcisim records only the seven channels used
  amplifier_time_constant: 0  # Biosemi ActiveTwo is DC-coupled

subjects:
  count: 5                    # Section 2.1.3: five participants

protocol:
  trials: 6
  led_frequencies: [7.4, 8.43, 9.1 (Section .7]
