#pragma once
// The three detectors of the real-time meal system (Ha 2021 Section 2.2.2: 128 Hz, 4 s windows
// sliding by 1 s; Section 2.1.4 for the algorithms), online:
//  * real: calibrated per subject on that subject's simulated offline session
//    (offline_session.hpp) recorded with the scenario's eeg section (the online rate and
//    channels), preprocessed by the SAME causal chain they meet online (a streaming elliptic
//    filter; zero-phase filtering is not available to an online system), the calibration epochs
//    cut from each cue's onset with the online window's length;
//  * oracle: their twins (models/decoders/oracle_decoder.hpp) on the person's true state, with
//    the configured false positives per minute turned into a per-hop probability.
// Every recorded block goes through each real detector's streaming preprocessor into its own
// window buffer; decide() takes the window that ends at the latest sample.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/kernel/random.hpp"
#include "engine/run/ha2021/offline_session.hpp"
#include "engine/scenario/scenario_config.hpp"
#include "models/decoders/ha2021/blink_detector.hpp"
#include "models/decoders/ha2021/chew_detector.hpp"
#include "models/decoders/ha2021/ssvep_detector.hpp"
#include "models/decoders/oracle_decoder.hpp"
#include "models/decoders/preprocessor.hpp"
#include "models/dsp/sos_filter.hpp"

namespace bcisim::run::ha2021 {

enum class MealDetector { kBlink = 0, kSsvep = 1, kEmg = 2 };
inline constexpr int kMealDetectorCount = 3;
const char* to_string(MealDetector d);

// One subject's calibrated detectors.
struct CalibratedMealDetectors {
  std::unique_ptr<decoders::ha2021::BlinkDetector> blink;
  std::unique_ptr<decoders::ha2021::SsvepDetector> ssvep;
  std::unique_ptr<decoders::ha2021::ChewDetector> chew;
};

// Calibrates subject `index`'s detectors on their simulated offline session (see the header).
// Throws std::invalid_argument when a detector cannot be calibrated (no blink found, ...).
// `fault` (tests) changes the offline recording before any detector sees it.
CalibratedMealDetectors calibrate_meal_detectors(const scenario::Scenario& scenario, std::uint64_t index,
                                                 const std::function<void(OfflineRecording&)>& fault = {});

struct MealDecision {
  int label = 0;         // blink/emg: 0 or 1; ssvep: the LED, 1-based
  double delay_s = 0.0;  // from the window's end to the delivery
  // The window held a NaN or an infinity (never in a sound run: the simulated EEG is finite);
  // the detector refused it (decoders::rejected_window()), so the label is no evidence.
  bool rejected = false;
};

// The real-time system's shared band-pass (online.acquisition_band), nullopt when none.
std::optional<dsp::Sos> acquisition_band(const scenario::Scenario& scenario);

class MealDetectorBank {
 public:
  // real: the subject's calibrated detectors (kept by reference), or nullptr for the oracle twins.
  MealDetectorBank(const scenario::Scenario& scenario, const CalibratedMealDetectors* real);

  bool real() const { return real_ != nullptr; }
  // A new block of the recording (recorded channels x n, uV), in order.
  void push(const Eigen::Ref<const Eigen::MatrixXd>& block);
  // The decision on the window ending at the latest sample; nullopt before a whole window.
  // true_label is the person's state for the oracle twin (the real detectors never see it).
  std::optional<MealDecision> decide(MealDetector detector, int true_label, kernel::RandomStream& rng);

 private:
  struct Stream {
    std::unique_ptr<decoders::StreamPreprocessor> preprocessor;
    Eigen::MatrixXd buffer;    // channels x window samples, oldest first
    Eigen::MatrixXd scratch;
  };
  const CalibratedMealDetectors* real_ = nullptr;
  std::int64_t window_samples_ = 0;
  std::int64_t recorded_ = 0;
  std::vector<Stream> streams_;                       // by MealDetector (real only)
  std::optional<dsp::SosFilter> acquisition_;         // online.acquisition_band over every channel (real only)
  Eigen::MatrixXd banded_;
  std::vector<decoders::OracleDecoder> oracles_;      // by MealDetector (oracle only)
};

}  // namespace bcisim::run::ha2021
