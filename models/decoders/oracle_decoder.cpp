#include "models/decoders/oracle_decoder.hpp"

#include <stdexcept>

namespace bcisim::decoders {

OracleDecoder::OracleDecoder(std::vector<int> labels, OracleOptions options) : options_(options) {
  for (int l : labels) {
    if (l != 0) classes_.push_back(l);
  }
  if (classes_.empty()) throw std::invalid_argument("oracle decoder: needs at least one non-zero label");
  auto probability = [](double p) { return p >= 0.0 && p <= 1.0; };
  if (!probability(options.accuracy) || !probability(options.false_positive_rate) || !probability(options.miss_share) ||
      !(options.latency_s >= 0.0)) {
    throw std::invalid_argument("oracle decoder: probabilities must be in [0, 1] and the latency >= 0");
  }
}

OracleDecoder OracleDecoder::perfect(std::vector<int> labels, double latency_s) {
  return OracleDecoder(std::move(labels), OracleOptions{.accuracy = 1.0, .false_positive_rate = 0.0, .miss_share = 0.5, .latency_s = latency_s});
}

Decision OracleDecoder::decide(int true_label, kernel::RandomStream& rng) const {
  if (true_label == 0) {
    if (!rng.bernoulli(options_.false_positive_rate)) return Decision{0, -1.0};
    return Decision{classes_[rng.uniform_index(classes_.size())], 1.0};
  }
  if (rng.bernoulli(options_.accuracy)) return Decision{true_label, 1.0};
  std::vector<int> wrong;
  for (int c : classes_) {
    if (c != true_label) wrong.push_back(c);
  }
  if (wrong.empty() || rng.bernoulli(options_.miss_share)) return Decision{0, -1.0};
  return Decision{wrong[rng.uniform_index(wrong.size())], 1.0};
}

}  // namespace bcisim::decoders
