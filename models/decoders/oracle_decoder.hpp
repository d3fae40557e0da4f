#pragma once
// Oracle twins of the decoders (DESIGN.md, "Decoders"): a decoder that knows the truth and
// errs as configured, so that a controller can be studied apart from decoding. It does not look
// at the EEG: the caller (the closed loop) passes the person's true state of the window.
//
//   true state present (label != 0): the right label with probability `accuracy`; otherwise a
//     miss (label 0) with probability `miss_share`, else a uniformly chosen wrong class;
//   true state absent (label 0): a false positive with probability `false_positive_rate`
//     (uniformly one of the classes), else 0.
// Each decision is delivered `latency_s` after the window ends. accuracy 1, false_positive_rate 0
// and a fixed latency make the perfect twin.
#include <vector>

#include "engine/kernel/random.hpp"
#include "models/decoders/decoder.hpp"

namespace bcisim::decoders {

struct OracleOptions {
  double accuracy = 1.0;             // P(right label | signal present)
  double false_positive_rate = 0.0;  // P(any detection | signal absent), per decision
  double miss_share = 0.5;           // share of the errors on present signals that are misses
  double latency_s = 0.1;            // decision delivery after the window ends, s
};

class OracleDecoder {
 public:
  // labels: the decoder family's labels, 0 (nothing) included (e.g. {0, 1, 2, 3} for SSVEP).
  OracleDecoder(std::vector<int> labels, OracleOptions options);
  static OracleDecoder perfect(std::vector<int> labels, double latency_s);

  Decision decide(int true_label, kernel::RandomStream& rng) const;
  double latency_s() const { return options_.latency_s; }
  const OracleOptions& options() const { return options_; }

 private:
  std::vector<int> classes_;  // the non-zero labels
  OracleOptions options_;
};

}  // namespace bcisim::decoders
