#pragma once
// The kernel's number formatter (engine/kernel/text_format.hpp), named in engine/run.
#include "engine/kernel/text_format.hpp"

namespace bcisim::run {

using kernel::count_of;
using kernel::format_double;

}  // namespace bcisim::run
