# Baseline "Only MI" of Table IX: open-loop on/off control. The links are moved in the fixed
# order 1, 2, 3 (no SSVEP); the link moves at a constant voltage while the MI decoder detects
# motor imagery; the person imagines until he sees the target reached, then rests.
extends: rakshit2020_proposed.yaml
name: rakshit2020_mi_only
description: Rakshit 2020 baseline - MI only (open loop, fixed link order), ten subjects x 10 trials.
person:
  link_selection: fixed_order
controller:
  strategy: mi_only
  mi_only_voltage: 2          # V: no figure in the paper (half the proposed v0)
