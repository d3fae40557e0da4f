#include "engine/run/rakshit2020/closed_loop_arm.hpp"

#include <numbers>
#include <stdexcept>

#include "engine/run/scenario_mapping.hpp"
#include "models/arm/arm_factory.hpp"
#include "models/arm/jaco_j2n6s300.hpp"

namespace bcisim::run {

arm::ArmOptions to_arm_options(const scenario::Scenario& sc) {
  arm::ArmOptions o;
  o.kind = sc.arm.kind;
  if (!sc.arm.urdf.empty()) o.urdf_path = sc.arm.urdf.string();
  o.gear_ratio = sc.arm.gear_ratio;
  o.gear_efficiency = sc.arm.efficiency;
  o.gravity_compensation = sc.arm.gravity_compensation;
  o.step_only_what_moves = sc.arm.step_only_what_moves;
  o.communication_step_s = sc.plant.communication_step;
  o.motor = to_motor_params(sc.plant.motor);
  o.solver = to_solver_options(sc.plant.solver);
  if (!sc.arm.home_deg.empty()) {
    for (std::size_t i = 0; i < sc.arm.home_deg.size() && i < arm::jaco::kJointNames.size(); ++i) {
      o.initial_joint_angles_rad[arm::jaco::kJointNames[i]] = sc.arm.home_deg[i] * std::numbers::pi / 180.0;
    }
  }
  return o;
}

std::unique_ptr<arm::ArmPlant> make_closed_loop_arm(const scenario::Scenario& sc) { return make_closed_loop_arm(to_arm_options(sc)); }

std::unique_ptr<arm::ArmPlant> make_closed_loop_arm(const arm::ArmOptions& options) {
  auto made = arm::make_arm_plant(options);
  if (!made) throw std::runtime_error("arm: " + made.error);
  return std::move(*made.value);
}

}  // namespace bcisim::run
