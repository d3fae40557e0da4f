# The proposed scheme with the decoders' oracle twins set to Table V's averages (CA as the
# accuracy on present signals, FPR per 1 s window), so the controller is studied apart from
# this simulation's decoders.
extends: rakshit2020_proposed.yaml
name: rakshit2020_proposed_oracle
description: Rakshit 2020 proposed scheme with oracle decoders at Table V's accuracy and FPR.
online:
  source: oracle
  ssvep_oracle: {accuracy: 0.959, false_positive_rate: 0.04, latency: 0.091}
  mi_oracle: {accuracy: 0.981, false_positive_rate: 0.04, latency: 0.422}
  p300_oracle: {accuracy: 0.933, false_positive_rate: 0.03, latency: 0.108}
