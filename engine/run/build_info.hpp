#pragma once
// Which bcisim made a result: the version (CMakeLists.txt's project version) and the git
// revision of the source tree it was built from (`git describe --always --dirty`; "-dirty" when
// the tree had uncommitted changes, "unknown" outside git). `bcisim --version` prints them and
// every metrics.json starts with them under "bcisim" (results/baselines/tolerances.yaml ignores
// the revision, which changes with every commit).
#include <string>

namespace bcisim::run {

std::string bcisim_version();
std::string bcisim_revision();

}  // namespace bcisim::run
