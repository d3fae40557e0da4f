# Paper 3's energy-optimal trajectory planner (Section 2) and Table 4: Fig. 5's path from
# (theta, phi) = (20, 25) to (90, 60) deg in steps of at most 10 deg (phi first, then theta; 11
# cubic segments of 0.5 s, one per 500 ms command), the free coefficients (a3, b3) of each
# segment minimising the integral of the arm's mechanical energy (eq. 7) by adaptive Simpson,
# found by DE/rand/1/bin with the printed F = 10 and with F = 0.5, by PSO and by IWO, 20 seeded
# runs each. The first DE plan is then followed by the ODE arm with its CVODE motors.
#   bcisim run scenarios/bhattacharyya_planner.yaml
name: bhattacharyya_planner
description: >-
  Bhattacharyya et al. Table 4: energy found and objective evaluations of DE (F = 10 as printed,
  and F = 0.5), PSO and IWO planning Fig. 5's path; the plan on the ODE arm.
experiment: bhattacharyya/planner
seed: 1

planner:
  via_theta: [20, 20, 20, 20, 20, 30, 40, 50, 60, 70, 80, 90]
  via_phi: [25, 35, 45, 55, 60, 60, 60, 60, 60, 60, 60, 60]
  segment_duration: 0.5
  energy_model: derived
  arm: {upper_length: 0.30, upper_mass: 2.0, fore_length: 0.35, fore_mass: 1.5, base_height: 1.4315, z_axis: up}
  optimizers: [de, de_conventional, pso, iwo]
  de: {population: 50, scale_factor: 10, conventional_scale_factor: 0.5, crossover: 0.8}
  max_iterations: 10000
  stall_iterations: 20
  runs: 20
  ode_arm: true
