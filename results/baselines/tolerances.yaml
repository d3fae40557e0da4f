# How `bcisim regress` compares a run of scenarios/regression/ with its baseline here
# (engine/run/regression/tolerances.hpp has the rules; README.md, "Keeping figures under
# regression", how to read the verdicts).
#
# Runs are deterministic: the same scenario and seed give the same bytes, with GCC or clang
# (CI checks both). Every value is therefore compared exactly; the one rule below is for the
# revision, which is not a figure. Add one only for a figure that may move for a reason outside
# bcisim (a library update), e.g.
#   - metric: "plant.**"        # glob: * one path segment, ** any; quote it
#     scenario: plant
#     relative: 1.0e-9          # |now - baseline| <= max(absolute, relative * |baseline|)
#   - metric: "files/**"        # the SHA-256 of every output file
#     ignore: true              # shown, never a regression
tolerances:
  # The git revision a run was made with (metrics.json "bcisim"): it changes with every commit.
  - metric: bcisim.revision
    ignore: true

# Is a moved mean outside its own noise? Welch's t-test between the baseline's and the run's
# values behind the mean (trials.csv rows), shown beside the exact verdict; p < alpha is
# "significant". alpha 0.01 rather than 0.05 because a suite run tests about twenty means at once.
significance:
  # The closed loop (Table IX): means over movements. metrics.json leaves out failed movements
  # (a joint limit cuts their trace short) and, for t_s, movements that never settled (empty cells).
  - metric: control.ess_pct.mean
    scenario: "closed_loop_*"
    column: ess_pct
    where: {status: "!failed*"}
  - metric: control.overshoot_pct.mean
    scenario: "closed_loop_*"
    column: overshoot_pct
    where: {status: "!failed*"}
  - metric: control.settling_s.mean
    scenario: "closed_loop_*"
    column: settling_s
    where: {status: "!failed*"}
  - metric: control.success_pct       # over every attempted movement: 100 x the mean of 0/1
    scenario: "closed_loop_*"
    column: success
    scale: 100
  # The decoders (Table V): means over subjects of the instance-block evaluation.
  - {metric: ssvep.ca, scenario: decoders, column: ca_pct, where: {decoder: ssvep, evaluation: instances}}
  - {metric: mi.ca, scenario: decoders, column: ca_pct, where: {decoder: mi, evaluation: instances}}
  - {metric: p300.ca, scenario: decoders, column: ca_pct, where: {decoder: p300, evaluation: instances}}
  - {metric: ssvep.kappa, scenario: decoders, column: kappa, where: {decoder: ssvep, evaluation: instances}}
  - {metric: mi.kappa, scenario: decoders, column: kappa, where: {decoder: mi, evaluation: instances}}
  - {metric: p300.kappa, scenario: decoders, column: kappa, where: {decoder: p300, evaluation: instances}}
