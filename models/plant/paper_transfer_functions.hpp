#pragma once
// The transfer functions of Section IV (Rakshit et al. 2020): controller G1(s) (eq. 17), motor
// G2(s) (eq. 18) and the paper's rounded motor (eq. 20). Open loop G(s) = G1(s) G2(s).
#include "models/plant/dc_motor_params.hpp"
#include "models/plant/transfer_function.hpp"

namespace bcisim::plant {

// G2(s) = θ(s)/E_a(s) = K_T / (L_a J_m s³ + (L_a B_m + R_a J_m) s² + (K_T K_E + R_a B_m) s),
// eq. (18), rad/V. (The paper prints "L_m J_m"; L_m is the armature inductance L_a of Table I.)
// Table I: 0.06 / (1.24e-5 s³ + 7.46e-4 s² + 3.72e-3 s).
TransferFunction dc_motor_transfer_function(const DcMotorParams& params = {});

// G2(s) with the rounded coefficients printed in eq. (20): 16.13 / (0.0033 s³ + 0.201 s² + s).
// REFERENCE.md writes 0.00333 and 0.2005 (the faithful 3-4 digit rounding of Table I). Only the
// coarser printed values 0.0033 / 0.201 give the margin 4.16 that REFERENCE.md attributes to the
// rounded eq. (20) (λ = 0.5, ΔT = 1 s): 0.0033/0.201 -> K* = 4.1613, 0.00333/0.2005 -> 4.1127
// (measured by stability_margin_gain; see tests/plant/stability_margin_test.cpp). So eq. (20)
// as printed is what this function returns.
TransferFunction rounded_eq20_motor_transfer_function();

// G1(s) = v0 ΔT (s + λ) / ((s + λ) + 1/(2 ΔT)), eq. (17). The paper's "1/2ΔT" is 1/(2ΔT): that is
// what the Padé steps before eq. (16) produce (the ratio simplifies to 2 v0 ΔT² x / (1 + 2ΔT x)
// with x = s + λ). v0_gain is the controller DC gain K (the paper sets v0 = K), lambda_per_s the
// speed decay rate λ (1/s), delta_t_s the interval between zero crossings ΔT (s).
// ΔT = 1 s, λ = 0.5 gives eq. (19): K (s + 0.5) / (s + 1).
TransferFunction p300_controller_transfer_function(double v0_gain, double lambda_per_s,
                                                   double delta_t_s);

// G1(s)|_{v0=1} · G2(s): the open loop without the gain K, as root_locus() expects.
TransferFunction paper_open_loop_without_gain(const DcMotorParams& params, double lambda_per_s,
                                              double delta_t_s);

}  // namespace bcisim::plant
