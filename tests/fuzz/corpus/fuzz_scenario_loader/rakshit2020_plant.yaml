# The armature-controlled DC motor of Rakshit, Konar, Nagar 2020 on its own: a voltage step
# response of the motor (CVODE), and the linear analysis of Section IV (root locus of G1(s)G2(s),
# stability margin on K, linear closed-loop step response).
name: rakshit2020_plant
description: >-
  Rakshit 2020 DC motor (Table I): 1 V step response of the motor at rest, and the
  Section IV root locus of G1(s)G2(s) with lambda = 0.5, Delta T = 1 s, K = 1.
seed: 1
experiment: rakshit2020/plant_step

plant:
  # Table I, "Parameters of the armature controlled DC motor"; G2(s) of eq. (18).
  motor:
    torque_constant: 0.06       # K_T, N*m/A
    back_emf_constant: 0.06     # K_E, V*s/rad
    armature_resistance: 1.2    # R_a, ohm
    armature_inductance: 0.020  # L_a, H
    rotor_inertia: 6.2e-4       # J_m, kg*m^2
    viscous_friction: 1e-4      # B_m, N*m*s/rad
  solver:
    relative_tolerance: 1e-10
    absolute_tolerance: 1e-12
    max_internal_steps: 100000
  communication_step: 0.001     # s, h of the zero-order hold

step_response:
  voltage: 1.0       # V, unit step of the armature voltage
  duration: 3.0      # s
  start_time: 0.1    # s, at rest before
  trace_every: 0.01  # s
  trace: false

analysis:
  # Section IV: "Delta T = 1 s, lambda = 0.5, and v0 = K, the controller DC gain", which turns
  # G1(s) of eq. (17) into K (s + 0.5) / (s + 1), eq. (19).
  lambda: 0.5     # 1/s, decay factor of eq. (11)
  delta_t: 1.0    # s, Delta T of eq. (14)-(17)
  gain: 1.0       # K = v0
  # exact: coefficients from the Table I values (margin about 4.11, see REFERENCE.md);
  # rounded_eq20: the rounded coefficients printed in eq. (20), G2(s) = 16.13 / (0.0033 s^3 +
  # 0.201 s^2 + s) (margin about 4.16; the paper states 0 < K < 4.12).
  coefficients: exact
  root_locus:
    k_max: 10
    points: 500
  step_duration: 60  # s
  step_dt: 0.001     # s
