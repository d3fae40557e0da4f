#pragma once
// The leaves of a metrics.json, each under one dotted path, for `bcisim regress`.
//
// Paths join object keys with '.' and array indices as "[i]":
//   control.ess_pct.mean, per_subject[3].control.success_pct, ssvep.classifier_comparison.mean_ca[0]
// A key that holds '.', '[', ']' or '"' is written in brackets and quotes (a["x.y"]) so that
// every path names one leaf. Leaves are numbers, strings, booleans and nulls (nlohmann writes a
// NaN or an infinity as null); an empty object or array is a leaf too, so that its appearance
// or disappearance is seen.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bcisim::run::regression {

struct MetricLeaf {
  std::string path;
  nlohmann::ordered_json value;
};

// Every leaf, in document order.
std::vector<MetricLeaf> metric_leaves(const nlohmann::ordered_json& document);

}  // namespace bcisim::run::regression
