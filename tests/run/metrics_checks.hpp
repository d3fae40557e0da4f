#pragma once
// Checks of a run's metrics tree shared by the run tests.
#include <cmath>

#include <nlohmann/json.hpp>

namespace bcisim::run_test {

// Floating-point values of a metrics tree that are NaN or infinite. (nlohmann::json keeps them as
// numbers but writes them as null, so searching the dump for "nan" could never fail.)
inline int non_finite_numbers(const nlohmann::ordered_json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>()) ? 0 : 1;
  int n = 0;
  if (j.is_structured())
    for (const auto& child : j) n += non_finite_numbers(child);
  return n;
}

}  // namespace bcisim::run_test
