# Regression: the DC motor of Rakshit 2020 alone (Table I on CVODE): the 1 V step response and
# the Section IV linear analysis (root locus of G1(s)G2(s), stability margin, linear step),
# exactly as shipped.
extends: ../rakshit2020_plant.yaml
name: regression_plant
