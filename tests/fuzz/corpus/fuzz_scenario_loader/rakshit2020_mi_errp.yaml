# Baseline "MI+ErrP" of Table IX (their ref. [14], Table XI): fixed link order, MI starts the
# link at a moderate constant speed, the ErrP the person releases on seeing it pass the target
# stops it, and the robot turns back by a fixed offset. The person's crossings elicit both a P300
# and an ErrP; FCz is added to the montage for the ErrP decoder (Fz, FCz, Cz).
extends: rakshit2020_proposed.yaml
name: rakshit2020_mi_errp
description: Rakshit 2020 baseline - MI + ErrP (fixed order, ErrP stop, fixed turn back), ten subjects x 10 trials.
eeg:
  channels: [Fz, FCz, C3, C4, Cz, P3, P4, Pz, O1, O2]
person:
  link_selection: fixed_order
  crossing_erps: [p300, errp]
controller:
  strategy: mi_errp
  errp_voltage: 2             # V: "moderate" (Section VII)
  errp_offset: 5              # deg: ref. [14]'s offset is not given in paper 1; about the coasting at 2 V
                              # (11.6 deg/s) over the ~0.45 s from a crossing to the ErrP's detection
