#pragma once
// The controller of ONE link movement of paper 1 (Rakshit 2020, Section II), on the generic
// Controller interface (models/control/controller.hpp) with paper 1's decisions as its commands.
//
// Besides the generic calls, the run calls begin_movement() when the link is selected (SSVEP
// decision, Section II.A; in the fixed-order MI+ErrP baseline, when the run moves on to the next
// link). It resets the movement state, so one controller object may serve successive movements.
// A controller drives one joint: control() reads measured[0] and writes voltages[0], which is
// voltage_v() of that link.
//
// Voltage sign: positive = clockwise = increasing joint angle (rotation.hpp).
#include <optional>
#include <span>
#include <variant>

#include "models/control/controller.hpp"
#include "models/plant/voltage_profile.hpp"
#include "models/control/rotation.hpp"

namespace bcisim::control {

// Paper 1's decisions (Table III and Section II.C).
struct MiDirection {  // the MI decoder says "MI present, direction r"
  Rotation rotation;
};
struct MiRest {};        // the MI decoder says "no MI"
struct P300Detected {};  // the P300 decoder saw the crossing's ERP
struct ErrpDetected {};  // the ErrP decoder saw the crossing's error potential
using LinkCommand = std::variant<MiDirection, MiRest, P300Detected, ErrpDetected>;

class LinkController : public Controller<LinkCommand> {
 public:
  virtual void begin_movement(double t_s, double start_angle_rad) = 0;

  // Dispatches to the hook of the decision; those a strategy does not use do nothing (the default).
  void on_command(double t_s, const LinkCommand& command) final;
  void control(double t_s, std::span<const double> measured_angles_rad, std::span<double> voltages_v) final {
    voltages_v[0] = voltage_v(t_s, measured_angles_rad[0]);
  }

  // Armature voltage to hold over [t_s, t_s + h], V.
  virtual double voltage_v(double t_s, double measured_angle_rad) = 0;

  // The command as the function of time it is, for a run that hands it to the motors at every
  // communication step instead of holding each tick's value over the control period (scenario
  // key controller.voltage_output: continuous): the function (plant::VoltageProfile) that gives
  // the voltage this controller commands at t_s and after, until a decision arrives or a tick
  // stops it. It changes at every discontinuity (motion start, reversal, the start and end of a
  // pause). Empty (the default) when there is no such function now: before the motion, after
  // the stop, or a controller whose voltage is piecewise constant anyway, which the ticks'
  // staircase then renders exactly. A pure query: the stop and time-out tests stay in
  // voltage_v() at the ticks.
  virtual std::optional<plant::VoltageProfile> continuous_voltage(double /*t_s*/) const { return std::nullopt; }

  // The hooks, one per decision (public so that a strategy's unit tests can call them directly).
  virtual void on_mi_direction(double t_s, Rotation r) = 0;
  virtual void on_mi_rest(double /*t_s*/) {}
  virtual void on_p300(double /*t_s*/) {}
  virtual void on_errp(double /*t_s*/) {}
};

}  // namespace bcisim::control
