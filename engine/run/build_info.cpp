#include "engine/run/build_info.hpp"

#include "bcisim_build_info.h"  // generated in the build tree by build_info.cmake

namespace bcisim::run {

std::string bcisim_version() { return BCISIM_VERSION; }
std::string bcisim_revision() { return BCISIM_REVISION; }

}  // namespace bcisim::run
