# The offline evaluation of Ha 2021 (Section 3.1, Tables 1 and 2) on the sessions of
# ha2021_synth.yaml: the triple-blink detector on FPz (elliptic 0.5-5 Hz band-pass, peaks above
# half the subject's mean blink height, three peaks 0.3-0.8 s apart, the CWT fallback), the SSVEP
# detector by EMSI on O1/Oz/O2 - Cz (elliptic 2-54 Hz; Oz alone and 3 s epochs as Table 1's other
# conditions; MSI and CCA beside it), the chewing detector on T7/T8 (high-pass 0.5 Hz, |x| moving
# average, derivative, |x| moving average, more than 2 s of samples above half the median).
# Thresholds per subject, leave-one-trial-out.
extends: ha2021_synth.yaml
name: ha2021_offline
description: >-
  Ha 2021 offline evaluation of the triple-blink, EMSI SSVEP and chewing EMG detectors on five
  simulated subjects (Tables 1, 2).
experiment: ha2021/offline

offline:
  ssvep_epochs: [3, 4]        # Table 1
  ssvep_single_channel: [Oz]  # Table 1's one-channel condition
