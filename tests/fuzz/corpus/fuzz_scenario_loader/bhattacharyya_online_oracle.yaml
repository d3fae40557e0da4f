# The online experiment of bhattacharyya_online.yaml with the decoder's oracle twin: each 500 ms
# decision is the person's intended movement with probability 0.7688 (Table 2's NB accuracy),
# otherwise one of the six other outputs at random. No EEG is simulated.
#   bcisim run scenarios/bhattacharyya_online_oracle.yaml
extends: bhattacharyya_online.yaml
name: bhattacharyya_online_oracle
description: >-
  Bhattacharyya et al. Table 3 with the six-class decoder's oracle twin at Table 2's 76.88 %.
online:
  decoder: oracle
  oracle_accuracy: 0.7688
