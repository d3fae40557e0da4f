#pragma once
// Checks of a run's metrics tree shared by the run tests.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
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

// The reason of the one entry of metrics.json's subjects_failed (issue 17), which must be
// `subject`'s; empty, with a test failure, when the list is missing, longer, or another's.
inline std::string only_failure_reason(const nlohmann::ordered_json& m, int subject) {
  if (!m.contains("subjects_failed") || m["subjects_failed"].size() != 1 || m["subjects_failed"][0]["subject"] != subject) {
    ADD_FAILURE() << "expected subjects_failed to list subject " << subject << " alone in\n" << m.dump(1);
    return {};
  }
  return m["subjects_failed"][0]["reason"].get<std::string>();
}

}  // namespace bcisim::run_test
