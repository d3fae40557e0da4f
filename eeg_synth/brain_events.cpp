#include "eeg_synth/brain_events.hpp"

#include <array>
#include <utility>

namespace bcisim::eeg {
namespace {
constexpr std::array<std::pair<MotorImagery, std::string_view>, 8> kMiNames = {{
    {MotorImagery::kLeftHand, "left_hand"},
    {MotorImagery::kRightHand, "right_hand"},
    {MotorImagery::kLeftFinger, "left_finger"},
    {MotorImagery::kRightFinger, "right_finger"},
    {MotorImagery::kLeftElbow, "left_elbow"},
    {MotorImagery::kRightElbow, "right_elbow"},
    {MotorImagery::kLeftShoulder, "left_shoulder"},
    {MotorImagery::kRightShoulder, "right_shoulder"},
}};
}  // namespace

std::string_view to_string(MotorImagery kind) {
  for (const auto& [k, n] : kMiNames)
    if (k == kind) return n;
  return "unknown";
}

std::optional<MotorImagery> motor_imagery_from_string(std::string_view name) {
  for (const auto& [k, n] : kMiNames)
    if (n == name) return k;
  return std::nullopt;
}

std::string_view to_string(ErpKind kind) { return kind == ErpKind::kP300 ? "p300" : "errp"; }

std::optional<ErpKind> erp_kind_from_string(std::string_view name) {
  if (name == "p300") return ErpKind::kP300;
  if (name == "errp") return ErpKind::kErrP;
  return std::nullopt;
}

}  // namespace bcisim::eeg
