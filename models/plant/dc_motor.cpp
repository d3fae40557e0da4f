#include "models/plant/dc_motor.hpp"

#include "engine/kernel/text_format.hpp"

#include <cvode/cvode_ls.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "models/plant/sundials_handles.hpp"

namespace bcisim::plant {

namespace {

// Augmented state: the motor (i, ω, θ) of eq. (18) followed by the energy ledger
// (∫V i, ∫R i², ∫B ω², ∫τ ω) dt in J. The ledger rows do not feed back into the motor rows.
constexpr sunindextype kStateSize = 7;
constexpr int kMotorStates = 3;
constexpr int kCurrent = 0;
constexpr int kSpeed = 1;
constexpr int kAngle = 2;
constexpr int kElectricalInput = 3;
constexpr int kResistiveLoss = 4;
constexpr int kViscousLoss = 5;
constexpr int kLoadWork = 6;

// CVodeGetReturnFlagName returns malloc'ed memory owned by the caller.
std::string cvode_flag_name(int flag) {
  char* raw = CVodeGetReturnFlagName(flag);
  std::string name = raw != nullptr ? raw : "UNKNOWN_FLAG";
  std::free(raw);
  return name;
}

std::string format_time(double t_s) { return kernel::format_double("%.9g s", t_s); }

std::optional<std::string> validate_options(const SolverOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.relative_tolerance) || !positive(o.absolute_tolerance))
    return "invalid SolverOptions: tolerances must be finite and > 0";
  if (!positive(o.energy_absolute_tolerance))
    return "invalid SolverOptions: energy_absolute_tolerance must be finite and > 0";
  if (o.max_internal_steps < 1) return "invalid SolverOptions: max_internal_steps must be >= 1";
  if (o.max_bdf_order < 1 || o.max_bdf_order > 5)
    return "invalid SolverOptions: max_bdf_order must be in 1..5";
  return std::nullopt;
}

}  // namespace

struct DcMotor::Impl {
  DcMotorParams params;
  SolverOptions options;
  double t_s = 0.0;
  // Inputs over the current step [segment_t0_s, segment_t1_s]: linear from (voltage_start_v,
  // load_start_n_m) to (held_voltage_v, held_load_n_m); equal ends for a zero-order hold. The
  // end values are the inputs "in effect" at the end of the step.
  double held_voltage_v = 0.0;
  double held_load_n_m = 0.0;
  double voltage_start_v = 0.0;
  double load_start_n_m = 0.0;
  double segment_t0_s = 0.0;
  double segment_t1_s = 1.0;

  double ramp(double t, double a, double b) const {
    if (a == b) return b;
    double u = (t - segment_t0_s) / (segment_t1_s - segment_t0_s);
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    return a + (b - a) * u;
  }
  VoltageProfile held_profile;   // added to the held or ramped voltage (voltage_profile.hpp)
  double voltage_at(double t) const { return ramp(t, voltage_start_v, held_voltage_v) + held_profile.at(t); }
  double load_at(double t) const { return ramp(t, load_start_n_m, held_load_n_m); }
  bool failed = false;
  std::string failure_reason;
  std::string last_cvode_message;  // filled by the CVODE error handler
  DcMotorSolverStats retired;      // counters of segments ended by CVodeReInit
  double initial_stored_j = 0.0;

  // Declaration order = reverse destruction order: context first, CVODE memory last.
  SunContextHandle context;
  NVectorHandle y;        // last good augmented state (at t_s)
  NVectorHandle y_out;    // CVode output buffer, copied into y only on success
  NVectorHandle abs_tol;  // per-component absolute tolerance (state units, J for the ledger)
  SunMatrixHandle jacobian;
  SunLinearSolverHandle linear_solver;
  CvodeMemoryHandle cvode;

  void fail(std::string why) {
    failed = true;
    failure_reason = std::move(why);
  }

  std::optional<std::string> setup(const DcMotorState& initial, double t0_s);
  DcMotorSolverStats live_stats() const;

  // eq. (18) in state form, plus the power terms of the energy ledger (W).
  static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void* user) {
    const auto& m = *static_cast<const Impl*>(user);
    const auto& p = m.params;
    const sunrealtype* y = N_VGetArrayPointer(yv);
    sunrealtype* f = N_VGetArrayPointer(ydot);
    const double v = m.voltage_at(t);
    const double load = m.load_at(t);
    f[kCurrent] = (v - p.armature_resistance * y[kCurrent] -
                   p.back_emf_constant * y[kSpeed]) / p.armature_inductance;
    f[kSpeed] = (p.torque_constant * y[kCurrent] - p.viscous_friction * y[kSpeed] -
                 load) / p.rotor_inertia;
    f[kAngle] = y[kSpeed];
    f[kElectricalInput] = v * y[kCurrent];
    f[kResistiveLoss] = p.armature_resistance * y[kCurrent] * y[kCurrent];
    f[kViscousLoss] = p.viscous_friction * y[kSpeed] * y[kSpeed];
    f[kLoadWork] = load * y[kSpeed];
    return 0;
  }

  // Analytic Jacobian ∂f/∂y. The motor block (eq. 18) is constant; the ledger rows depend on
  // i and ω. The ledger columns are zero (energies never feed back). J is zeroed here rather than
  // relying on CVODE having done so.
  static int jac(sunrealtype t, N_Vector yv, N_Vector, SUNMatrix J, void* user, N_Vector,
                 N_Vector, N_Vector) {
    const auto& m = *static_cast<const Impl*>(user);
    const auto& p = m.params;
    const sunrealtype* y = N_VGetArrayPointer(yv);
    SUNMatZero(J);
    SM_ELEMENT_D(J, kCurrent, kCurrent) = -p.armature_resistance / p.armature_inductance;
    SM_ELEMENT_D(J, kCurrent, kSpeed) = -p.back_emf_constant / p.armature_inductance;
    SM_ELEMENT_D(J, kCurrent, kAngle) = 0.0;
    SM_ELEMENT_D(J, kSpeed, kCurrent) = p.torque_constant / p.rotor_inertia;
    SM_ELEMENT_D(J, kSpeed, kSpeed) = -p.viscous_friction / p.rotor_inertia;
    SM_ELEMENT_D(J, kSpeed, kAngle) = 0.0;
    SM_ELEMENT_D(J, kAngle, kCurrent) = 0.0;
    SM_ELEMENT_D(J, kAngle, kSpeed) = 1.0;
    SM_ELEMENT_D(J, kAngle, kAngle) = 0.0;
    SM_ELEMENT_D(J, kElectricalInput, kCurrent) = m.voltage_at(t);
    SM_ELEMENT_D(J, kResistiveLoss, kCurrent) = 2.0 * p.armature_resistance * y[kCurrent];
    SM_ELEMENT_D(J, kViscousLoss, kSpeed) = 2.0 * p.viscous_friction * y[kSpeed];
    SM_ELEMENT_D(J, kLoadWork, kSpeed) = m.load_at(t);
    return 0;
  }

  // Keeps CVODE's message for the failure reason instead of printing it to stderr.
  static void error_handler(int error_code, const char* module, const char* function, char* msg,
                            void* user) {
    if (error_code >= 0) return;   // warnings are not failures
    auto& m = *static_cast<Impl*>(user);
    m.last_cvode_message = std::string(module != nullptr ? module : "") + "/" +
                           (function != nullptr ? function : "") + ": " +
                           (msg != nullptr ? msg : "");
  }
};

std::optional<std::string> DcMotor::Impl::setup(const DcMotorState& initial, double t0_s) {
  SUNContext raw_context = nullptr;
  if (SUNContext_Create(nullptr, &raw_context) != 0 || raw_context == nullptr)
    return "SUNContext_Create failed";
  context.reset(raw_context);
  SUNContext ctx = context.get();

  y.reset(N_VNew_Serial(kStateSize, ctx));
  y_out.reset(N_VNew_Serial(kStateSize, ctx));
  abs_tol.reset(N_VNew_Serial(kStateSize, ctx));
  if (!y || !y_out || !abs_tol) return "N_VNew_Serial failed";
  N_VConst(0.0, y.get());
  sunrealtype* yv = N_VGetArrayPointer(y.get());
  yv[kCurrent] = initial.current_a;
  yv[kSpeed] = initial.speed_rad_s;
  yv[kAngle] = initial.angle_rad;
  sunrealtype* tol = N_VGetArrayPointer(abs_tol.get());
  for (int k = 0; k < kStateSize; ++k)
    tol[k] = k < kMotorStates ? options.absolute_tolerance : options.energy_absolute_tolerance;

  jacobian.reset(SUNDenseMatrix(kStateSize, kStateSize, ctx));
  if (!jacobian) return "SUNDenseMatrix failed";
  linear_solver.reset(SUNLinSol_Dense(y.get(), jacobian.get(), ctx));
  if (!linear_solver) return "SUNLinSol_Dense failed";
  cvode.reset(CVodeCreate(CV_BDF, ctx));
  if (!cvode) return "CVodeCreate failed";
  void* mem = cvode.get();

  auto check = [this](int flag, const char* call) -> std::optional<std::string> {
    if (flag >= 0) return std::nullopt;
    return std::string(call) + " failed: " + cvode_flag_name(flag) + " " + last_cvode_message;
  };
  std::optional<std::string> e;
  if ((e = check(CVodeSetErrHandlerFn(mem, &Impl::error_handler, this), "CVodeSetErrHandlerFn")))
    return e;
  if ((e = check(CVodeInit(mem, &Impl::rhs, t0_s, y.get()), "CVodeInit"))) return e;
  if ((e = check(CVodeSetUserData(mem, this), "CVodeSetUserData"))) return e;
  if ((e = check(CVodeSVtolerances(mem, options.relative_tolerance, abs_tol.get()),
                 "CVodeSVtolerances")))
    return e;
  if ((e = check(CVodeSetLinearSolver(mem, linear_solver.get(), jacobian.get()),
                 "CVodeSetLinearSolver")))
    return e;
  if ((e = check(CVodeSetJacFn(mem, &Impl::jac), "CVodeSetJacFn"))) return e;
  if ((e = check(CVodeSetMaxNumSteps(mem, options.max_internal_steps), "CVodeSetMaxNumSteps")))
    return e;
  if ((e = check(CVodeSetMaxOrd(mem, options.max_bdf_order), "CVodeSetMaxOrd"))) return e;
  return std::nullopt;
}

DcMotorSolverStats DcMotor::Impl::live_stats() const {
  DcMotorSolverStats s = retired;
  if (!cvode) return s;
  long n = 0;
  if (CVodeGetNumSteps(cvode.get(), &n) == CV_SUCCESS) s.steps += n;
  if (CVodeGetNumRhsEvals(cvode.get(), &n) == CV_SUCCESS) s.rhs_evaluations += n;
  if (CVodeGetNumJacEvals(cvode.get(), &n) == CV_SUCCESS) s.jacobian_evaluations += n;
  if (CVodeGetNumErrTestFails(cvode.get(), &n) == CV_SUCCESS) s.error_test_failures += n;
  return s;
}

DcMotor::DcMotor(const DcMotorParams& params, const SolverOptions& options,
                 const DcMotorState& initial, double t0_s)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.params = params;
  m.options = options;
  m.t_s = t0_s;
  if (auto e = params.validate()) {
    m.fail(*e);
    return;
  }
  if (auto e = validate_options(options)) {
    m.fail(*e);
    return;
  }
  if (!std::isfinite(t0_s) || !std::isfinite(initial.current_a) ||
      !std::isfinite(initial.speed_rad_s) || !std::isfinite(initial.angle_rad)) {
    m.fail("invalid DcMotor initial state or start time: values must be finite");
    return;
  }
  m.initial_stored_j =
      0.5 * params.armature_inductance * initial.current_a * initial.current_a +
      0.5 * params.rotor_inertia * initial.speed_rad_s * initial.speed_rad_s;
  if (auto e = m.setup(initial, t0_s)) m.fail(*e);
}

DcMotor::~DcMotor() = default;
DcMotor::DcMotor(DcMotor&&) noexcept = default;
DcMotor& DcMotor::operator=(DcMotor&&) noexcept = default;

StepResult DcMotor::advance_to(double t_end_s, double voltage_v, double load_torque_n_m) {
  return advance(t_end_s, voltage_v, load_torque_n_m, false, VoltageProfile{});
}

StepResult DcMotor::advance_to(double t_end_s, double voltage_v, double load_torque_n_m, const VoltageProfile& extra) {
  return advance(t_end_s, voltage_v, load_torque_n_m, false, extra);
}

StepResult DcMotor::advance_to_ramped(double t_end_s, double voltage_v, double load_torque_n_m) {
  return advance(t_end_s, voltage_v, load_torque_n_m, true, VoltageProfile{});
}

StepResult DcMotor::advance_to_ramped(double t_end_s, double voltage_v, double load_torque_n_m, const VoltageProfile& extra) {
  return advance(t_end_s, voltage_v, load_torque_n_m, true, extra);
}

StepResult DcMotor::advance(double t_end_s, double voltage_v, double load_torque_n_m, bool ramped, const VoltageProfile& extra) {
  if (!impl_) return StepResult::failure("DcMotor used after move", 0.0);
  Impl& m = *impl_;
  if (m.failed) return StepResult::failure(m.failure_reason, m.t_s);

  if (!std::isfinite(t_end_s) || !std::isfinite(voltage_v) || !std::isfinite(load_torque_n_m) || !extra.finite() ||
      !std::isfinite(extra.at(t_end_s))) {
    char buf[220];
    std::snprintf(buf, sizeof buf, "non-finite input (t_end %g s, voltage %g V + %g exp(-%g (t - %g)) V, load %g N·m)",
                  t_end_s, voltage_v, extra.amplitude_v, extra.decay_per_s, extra.t_ref_s, load_torque_n_m);
    m.fail(std::string(buf) + " at t = " + format_time(m.t_s));
    return StepResult::failure(m.failure_reason, m.t_s);
  }
  if (t_end_s < m.t_s) {
    m.fail("t_end " + format_time(t_end_s) + " is before the current time " + format_time(m.t_s));
    return StepResult::failure(m.failure_reason, m.t_s);
  }
  if (t_end_s == m.t_s) return StepResult::success(m.t_s);

  void* mem = m.cvode.get();
  m.segment_t0_s = m.t_s;
  m.segment_t1_s = t_end_s;
  if (ramped && extra == m.held_profile) {
    // First-order hold: continuous inputs, no restart.
    m.voltage_start_v = m.held_voltage_v;
    m.load_start_n_m = m.held_load_n_m;
    m.held_voltage_v = voltage_v;
    m.held_load_n_m = load_torque_n_m;
  } else if (voltage_v != m.held_voltage_v || load_torque_n_m != m.held_load_n_m || extra != m.held_profile) {
    // A jump of the held input is a discontinuity of the right-hand side: restart the BDF
    // history at the jump (CVODE's error estimator and Nordsieck history assume a smooth f).
    const DcMotorSolverStats before = m.live_stats();
    m.held_voltage_v = voltage_v;
    m.held_load_n_m = load_torque_n_m;
    m.voltage_start_v = voltage_v;
    m.load_start_n_m = load_torque_n_m;
    m.held_profile = extra;
    const int flag = CVodeReInit(mem, m.t_s, m.y.get());
    if (flag < 0) {
      m.fail("CVodeReInit failed: " + cvode_flag_name(flag) + " at t = " + format_time(m.t_s) +
             " " + m.last_cvode_message);
      return StepResult::failure(m.failure_reason, m.t_s);
    }
    m.retired = before;
    m.retired.reinitializations += 1;
  } else {
    m.voltage_start_v = m.held_voltage_v;  // held as before (after a ramp: at its end value)
    m.load_start_n_m = m.held_load_n_m;
  }

  int flag = CVodeSetStopTime(mem, t_end_s);
  if (flag < 0) {
    m.fail("CVodeSetStopTime failed: " + cvode_flag_name(flag) + " at t = " + format_time(m.t_s));
    return StepResult::failure(m.failure_reason, m.t_s);
  }
  sunrealtype t_reached = m.t_s;
  flag = CVode(mem, t_end_s, m.y_out.get(), &t_reached, CV_NORMAL);
  if (flag < 0) {
    m.fail(cvode_flag_name(flag) + " at t = " + format_time(t_reached) + " (advancing to " +
           format_time(t_end_s) + "): " + m.last_cvode_message);
    return StepResult::failure(m.failure_reason, m.t_s);
  }
  const sunrealtype* yo = N_VGetArrayPointer(m.y_out.get());
  for (int k = 0; k < kStateSize; ++k) {
    if (!std::isfinite(yo[k])) {
      m.fail(std::string(k < kMotorStates ? "non-finite motor state" : "non-finite energy ledger") +
             " at t = " + format_time(t_reached));
      return StepResult::failure(m.failure_reason, m.t_s);
    }
  }
  N_VScale(1.0, m.y_out.get(), m.y.get());
  // With the stop time armed CVODE returns exactly at t_end; store the caller's value so the
  // motor's clock is the integer-derived one, bit for bit.
  m.t_s = t_end_s;
  return StepResult::success(m.t_s);
}

double DcMotor::time_s() const { return impl_->t_s; }

DcMotorState DcMotor::state() const {
  if (!impl_->y) return {};
  const sunrealtype* y = N_VGetArrayPointer(impl_->y.get());
  return DcMotorState{y[kCurrent], y[kSpeed], y[kAngle]};
}

EnergyLedger DcMotor::energy() const {
  const Impl& m = *impl_;
  EnergyLedger e;
  e.initial_stored_j = m.initial_stored_j;
  if (!m.y) return e;
  const sunrealtype* y = N_VGetArrayPointer(m.y.get());
  e.electrical_input_j = y[kElectricalInput];
  e.resistive_loss_j = y[kResistiveLoss];
  e.viscous_loss_j = y[kViscousLoss];
  e.load_work_j = y[kLoadWork];
  const DcMotorState s = state();
  e.magnetic_stored_j = 0.5 * m.params.armature_inductance * s.current_a * s.current_a;
  e.kinetic_stored_j = 0.5 * m.params.rotor_inertia * s.speed_rad_s * s.speed_rad_s;
  return e;
}

DcMotorSolverStats DcMotor::stats() const { return impl_->live_stats(); }
const DcMotorParams& DcMotor::params() const { return impl_->params; }
bool DcMotor::failed() const { return !impl_ || impl_->failed; }
const std::string& DcMotor::failure_reason() const { return impl_->failure_reason; }

}  // namespace bcisim::plant
