#pragma once
// The robot arm every closed loop drives (models/arm): which robot, its URDF and gears. Shared by the systems.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/schema.hpp"

namespace bcisim::scenario {

// ---- arm ------------------------------------------------------------------------------------
inline constexpr std::array<std::string_view, 2> kArmKindChoices{"jaco_ode", "none"};

struct ArmConfig {
  std::string kind = "jaco_ode";
  std::filesystem::path urdf;                     // empty: models/arm/robots/j2n6s300.urdf
  double gear_ratio = 160.0;                      // REFERENCE.md: Jaco transmission ratio
  double efficiency = 0.9;
  bool gravity_compensation = true;
  bool step_only_what_moves = true;
  std::vector<double> home_deg{};                 // empty: the URDF's home pose
  bool operator==(const ArmConfig&) const = default;
};

template <class V>
void visit_fields(V& v, ArmConfig& c) {
  v.string("kind", c.kind,
           {.choices = kArmKindChoices,
            .doc = "jaco_ode: the Jaco j2n6s300 on ODE, joints 1-3 driven by the CVODE motors, 4-6 held; "
                   "none: the motors alone, link angle = motor angle / gear_ratio (no gravity)"});
  v.path("urdf", c.urdf, {.doc = "URDF of the arm (default: models/arm/robots/j2n6s300.urdf)"});
  v.number("gear_ratio", c.gear_ratio, {.min = 1, .max = 10000, .doc = "Motor turns per link turn (Jaco: 160)"});
  v.number("efficiency", c.efficiency, {.min = 0, .min_exclusive = true, .max = 1, .doc = "Gear efficiency (power out / power in)"});
  v.boolean("gravity_compensation", c.gravity_compensation,
            {.doc = "The drive adds the holding voltage of the pose's gravity torque to the commanded voltage "
                    "(the robot's low-level drive holds the arm; the BCI commands motion on top)"});
  v.boolean("step_only_what_moves", c.step_only_what_moves,
            {.doc = "Weld the held and braked joints in the ODE arm and skip the steps of an arm locked at rest "
                    "(models/arm/geared_ode_arm.hpp, point 6): the same motion to first order in the communication step, "
                    "several times cheaper; false steps the full articulated arm with every joint a servo"});
  v.number_list("home", c.home_deg,
                {.unit = "deg", .min = -360, .max = 360, .max_size = 6,
                 .doc = "Start pose of the six joints (empty: the URDF's home pose)"});
}

}  // namespace bcisim::scenario
