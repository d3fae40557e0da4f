# The proposed scheme of Rakshit, Konar, Nagar 2020 (Sections II, IV, VII; Table IX, last column)
# closed through the simulated brain: ten simulated subjects each move the Jaco's first three
# links to targets in 10 trials (100 sessions, as Table IX averages over). Per movement the person
# picks the link with the largest remaining error and gazes at its LED (SSVEP selects the link),
# imagines the direction (MI starts it at v0), and every crossing of the target he sees elicits a
# P300 whose detection reverses the link; the voltage decays as v0 exp(-lambda t) (eq. (11)) and
# the link stops below epsilon. The decoders are calibrated per subject on the calibration
# session of rakshit2020_calibration.yaml (cached in results/.calibration_cache).
extends: rakshit2020_decoders.yaml
name: rakshit2020_proposed
description: >-
  Rakshit 2020 proposed scheme (SSVEP link selection, MI direction, P300 reversal with
  exponentially decaying speed) on the ODE Jaco with CVODE motors, ten subjects x 10 trials,
  real decoders.
experiment: rakshit2020/closed_loop

plant:
  solver:
    # Looser than the plant scenario's 1e-10 (which checks CVODE against the analytic step):
    # the geared arm restarts the BDF history at every 1 ms step (the load torque changes), and
    # 1e-8 is 1.5x faster with trials.csv equal to 6 digits (measured on 4 trials).
    relative_tolerance: 1.0e-8
    absolute_tolerance: 1.0e-10

arm:
  kind: jaco_ode
  gear_ratio: 160             # REFERENCE.md: Jaco transmission ratio
  efficiency: 0.9
  gravity_compensation: true

task:
  trials: 10                  # per subject: 10 x 10 subjects = the 100 sessions of Table IX
  links: ["1", "2", "3"]      # Section II: the first three links
  move_min: 10                # deg; the paper gives no target range
  move_max: 30                # deg; within the reach of eq. (11): v0/lambda x 0.1 rad/s per V = 46 deg, less the motor lag
  tolerance_pct: 2            # Section VII: 2 % band
  movement_time_limit: 60     # s
  settle_hold: 2              # s

person:
  link_selection: largest_error   # Section II.A: the user's choice
  crossing_erps: [p300]

controller:
  strategy: p300_reversal
  v0: 4                       # V: below the stability margin K < 4.11 (Section IV, Table I)
  lambda: 0.5                 # 1/s: Table X's best
  epsilon: 0.1                # V
  decay: continuous
  control_period: 0.01        # s

online:
  source: real
  window: 1                   # s, Section V.C
  hop: 0.1                    # s
