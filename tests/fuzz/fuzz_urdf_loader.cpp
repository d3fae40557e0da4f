// Fuzz harness: the URDF loader (urdfdom; meshes through assimp) and the ODE articulation
// builder (models/arm/robot_description.hpp, ode_articulated_arm.hpp).
//
// The input is written as fuzzed.urdf beside the shipped unit-box meshes (unit_box.obj,
// unit_box.stl), so a <mesh filename="unit_box.obj"/> resolves. Contract:
//   - load_robot_description never throws: it returns a description or an error that names
//     the file ("<file>: ..." or "<file>:<line>:<col>: ...");
//   - a description builds into an ODE arm or gives a non-empty reason, never throws and never
//     makes ODE abort (ODE's own argument checks end the process: the builder must refuse
//     unphysical masses before ODE sees them);
//   - a built arm steps (gravity only, 1 ms, 20 steps) without a crash, each step either fine
//     or reporting a reason (a non-finite result is undone, never kept);
//   - nothing is written.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "models/arm/ode_articulated_arm.hpp"
#include "models/arm/robot_description.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {
namespace fs = std::filesystem;

const fs::path& folder() {
  static const fs::path dir = [] {
    const fs::path d = bcisim::fuzz::scratch_dir("urdf");
    for (const char* mesh : {"unit_box.obj", "unit_box.stl"})
      fs::copy_file(fs::path(BCISIM_SOURCE_DIR) / "models/arm/robots/meshes" / mesh, d / mesh, fs::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bcisim::fuzz::require;
  const fs::path& dir = folder();
  const fs::path file = dir / "fuzzed.urdf";
  bcisim::fuzz::write_bytes(file, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const auto robot = bcisim::arm::load_robot_description(file.string());
    if (!robot) {
      require(!robot.error.empty() && std::string_view(robot.error).starts_with(file.string()), "a URDF error names the file",
              robot.error);
    } else {
      const std::vector<double> zeros(robot.value->joints.size(), 0.0);
      auto arm = bcisim::arm::OdeArticulatedArm::build(*robot.value, zeros, {});
      if (!arm) {
        require(!arm.error.empty(), "a refused arm says why");
      } else {
        for (int k = 0; k < 20; ++k)
          if (const auto failure = (*arm.value)->step(1e-3)) break;
      }
    }
  } catch (const std::exception& e) {
    bcisim::fuzz::violated("nothing escapes the URDF loader or the arm builder", e.what());
  }
  bcisim::fuzz::require_nothing_written(dir, {"fuzzed.urdf", "unit_box.obj", "unit_box.stl"});
  return 0;
}
