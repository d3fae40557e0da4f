# Table X of Rakshit 2020: the proposed scheme at lambda = 0.1, 0.5 and 1 (v0 = 4 V), with the
# decoders' oracle twins at Table V's figures (the controller apart from this simulation's decoders;
# --set online.source=real for the real ones).
#   bcisim sweep scenarios/rakshit2020_lambda_sweep.yaml --out results/lambda_sweep [-j 2]
# writes one complete run per lambda under points/ and sweep.csv (control.* aggregates per point).
extends: rakshit2020_proposed_oracle.yaml
name: rakshit2020_lambda_sweep
description: Rakshit 2020 Table X - the proposed scheme swept over the decay factor lambda.
sweep:
  grid: ["controller.lambda=0.1,0.5,1"]
