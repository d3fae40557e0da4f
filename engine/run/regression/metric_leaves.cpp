#include "engine/run/regression/metric_leaves.hpp"

namespace bcisim::run::regression {
namespace {

std::string key_segment(const std::string& prefix, const std::string& key) {
  if (key.find_first_of(".[]\"") != std::string::npos || key.empty()) {
    std::string quoted = "[\"";
    for (const char c : key) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    return prefix + quoted + "\"]";
  }
  return prefix.empty() ? key : prefix + "." + key;
}

void collect(const nlohmann::ordered_json& node, const std::string& path, std::vector<MetricLeaf>& out) {
  if (node.is_object() && !node.empty()) {
    for (const auto& [key, child] : node.items()) collect(child, key_segment(path, key), out);
  } else if (node.is_array() && !node.empty()) {
    for (std::size_t i = 0; i < node.size(); ++i) collect(node[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    out.push_back({path, node});
  }
}

}  // namespace

std::vector<MetricLeaf> metric_leaves(const nlohmann::ordered_json& document) {
  std::vector<MetricLeaf> out;
  collect(document, "", out);
  return out;
}

}  // namespace bcisim::run::regression
