# "Only MI" with the MI decoder's oracle twin at Table V's figures.
extends: rakshit2020_mi_only.yaml
name: rakshit2020_mi_only_oracle
description: Rakshit 2020 baseline MI only, oracle MI decoder at Table V's accuracy and FPR.
online:
  source: oracle
  mi_oracle: {accuracy: 0.981, false_positive_rate: 0.04, latency: 0.422}
