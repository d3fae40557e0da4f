#include "engine/run/subject_failures.hpp"

#include <stdexcept>

#include "engine/scenario/scenario_error.hpp"

namespace bcisim::run {

std::string current_failure_reason() {
  try {
    throw;
  } catch (const std::exception& e) {
    return scenario::single_line(e.what());
  } catch (...) {
    return "unknown error";
  }
}

nlohmann::ordered_json failures_json(const std::vector<SubjectFailure>& failures) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const SubjectFailure& f : failures) a.push_back({{"subject", f.subject}, {"reason", f.reason}});
  return a;
}

void record_failures(kernel::EventLog& log, kernel::Time t, const std::vector<SubjectFailure>& failures, const std::string& what) {
  for (const SubjectFailure& f : failures) {
    std::vector<kernel::Field> fields{{"subject", static_cast<std::int64_t>(f.subject)}};
    if (!what.empty()) fields.emplace_back("of", what);
    fields.emplace_back("reason", f.reason);
    log.record(t, "evaluation", "failure", std::move(fields));
  }
}

std::string failures_text(const std::vector<SubjectFailure>& failures, const std::string& prefix) {
  std::string s;
  for (const SubjectFailure& f : failures) s += "  failed: " + prefix + "subject " + std::to_string(f.subject) + ": " + f.reason + "\n";
  return s;
}

nlohmann::ordered_json mean_or_null(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

nlohmann::ordered_json per_subject_or_null(const std::vector<std::optional<double>>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const std::optional<double>& x : v) a.push_back(x ? nlohmann::ordered_json(*x) : nlohmann::ordered_json(nullptr));
  return a;
}

}  // namespace bcisim::run
