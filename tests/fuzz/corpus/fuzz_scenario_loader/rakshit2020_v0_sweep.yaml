# The start-up voltage v0 = K of the proposed scheme across the root-locus stability margin of
# Section IV (0 < K < 4.11 with Table I's values, lambda = 0.5; `bcisim analyze root-locus`):
# from well inside to twice the margin. The linear analysis says the loop of eq. (17)-(20)
# becomes unstable above the margin; the switched P300 loop is measured here, with the decoders'
# oracle twins at Table V's figures (--set online.source=real for the real decoders).
#   bcisim sweep scenarios/rakshit2020_v0_sweep.yaml --out results/v0_sweep [-j 2]
extends: rakshit2020_proposed_oracle.yaml
name: rakshit2020_v0_sweep
description: Rakshit 2020 proposed scheme swept over v0 across the stability margin K < 4.11.
sweep:
  grid: ["controller.v0=1,2,3,4,4.5,6,8"]
