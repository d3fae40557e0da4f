#pragma once
// The decoder interface (DESIGN.md, "Decoders").
//
// A decoder is split in two halves that meet at the preprocessed signal:
//  * its PreprocessSpec (CAR over every recorded channel, then a 6th-order elliptic band-pass,
//    then the decoder's channels) is applied by the caller to the CONTINUOUS recording: zero-phase
//    (sosfiltfilt) offline, causal (a streaming SosFilter) online - see preprocessor.hpp. Epochs
//    are cut from the filtered stream, so a 0.1 Hz edge does not ring at every window's start;
//  * calibrate() and decode() see only preprocessed epochs of the decoder's own channels.
// Calibration epochs carry a label and a group (the repetition of the calibration session they
// came from), so that evaluations can split by instance (Section V.E) rather than by window.
//
// Every decoder also states the window it decides on and a MODELLED processing time: the delay
// between the end of the window and the delivery of its decision inside the simulation (never a
// wall-clock measurement; defaults from the CT row of Table V).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "engine/kernel/random.hpp"
#include "models/dsp/iir_design.hpp"

namespace bcisim::decoders {

struct PreprocessSpec {
  bool common_average_reference = true;  // Section III.A: CAR over all recorded channels
  dsp::BandSpec band{};                  // the decoder's band-pass (Section III.B-D)
  int order_n = 3;                       // scipy N: a 6th-order band-pass (REFERENCE.md, "Filters")
  double passband_ripple_db = 1.0;
  double stopband_attenuation_db = 60.0;
  std::vector<std::string> channels;     // kept after CAR and filtering, in this order
};

// One preprocessed epoch: the decoder's channels x samples, microvolts.
struct Epoch {
  Eigen::MatrixXd data;
  int label = 0;
  int group = 0;  // calibration repetition (instance) the epoch belongs to
};

struct Decision {
  int label = 0;       // 0 = nothing detected; otherwise the decoder's class (see each decoder)
  double score = 0.0;  // signed confidence of the last stage (positive: the chosen class)
  // The window held a NaN or an infinity (a fault upstream: the recording, the preprocessing):
  // no decision was made. Every feature of such a window would be NaN and a classifier's
  // comparisons with NaN pick an arbitrary class, so the decoder does not look at it; label is 0
  // and score 0, so nothing non-finite flows on, and the caller must count or fail on it (the
  // closed loop fails the trial with its reason: engine/run/decoding/online_decoding.hpp).
  bool rejected = false;
};

// True when every sample of the window is finite; decode() answers rejected_window() otherwise.
inline bool finite_window(const Eigen::MatrixXd& window) { return window.allFinite(); }
inline Decision rejected_window() { return Decision{.label = 0, .score = 0.0, .rejected = true}; }

class Decoder {
 public:
  virtual ~Decoder() = default;
  virtual std::string name() const = 0;
  virtual const PreprocessSpec& preprocess() const = 0;
  // Length of the windows decode() expects (and of the calibration epochs), s.
  virtual double window_s() const = 0;
  // Modelled processing time of one decode(), s (simulated, Table V "Time (s)").
  virtual double processing_time_s() const = 0;
  // Labels this decoder can output, 0 (nothing) included, ascending.
  virtual std::vector<int> labels() const = 0;
  virtual void calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& rng) = 0;
  // A window with a non-finite sample gives rejected_window(), never a NaN score or a throw.
  virtual Decision decode(const Eigen::MatrixXd& window) const = 0;
  virtual nlohmann::json to_json() const = 0;
  virtual void load_json(const nlohmann::json& j) = 0;
};

}  // namespace bcisim::decoders
