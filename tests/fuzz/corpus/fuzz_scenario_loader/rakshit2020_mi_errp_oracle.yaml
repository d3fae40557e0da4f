# "MI+ErrP" with oracle twins: MI at Table V's figures, the ErrP decoder at the P300's (paper 1
# reports no ErrP figures).
extends: rakshit2020_mi_errp.yaml
name: rakshit2020_mi_errp_oracle
description: Rakshit 2020 baseline MI + ErrP with oracle decoders.
online:
  source: oracle
  mi_oracle: {accuracy: 0.981, false_positive_rate: 0.04, latency: 0.422}
  errp_oracle: {accuracy: 0.933, false_positive_rate: 0.03, latency: 0.108}
