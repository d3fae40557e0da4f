#pragma once
// Unit conversions used across the tree, in one place. Angles are radians everywhere inside
// bcisim; degrees appear only where people read or write them (scenario keys such as task.move_min,
// trials.csv, electrode positions of the 10-20 montage).
#include <numbers>

namespace bcisim::kernel {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace bcisim::kernel
