#pragma once
// Online decoding in the closed loop (Rakshit 2020 Section V.C: "each of the three brain
// signals are observed with a moving time window of 1 s").
//
// Per subject, each decoder family the strategy needs (scenario::rakshit2020::DecoderFamily) is
//  * real: the configured decoder of Section III, calibrated on that subject's simulated
//    calibration session (Section V.B) with the SAME causal preprocessing it meets online (a
//    streaming 6th-order elliptic band-pass after CAR; zero-phase filtering is not available to
//    an online system, and its phase differs, which would misplace the P300 in the window); the
//    calibration epochs have the online window's length. Calibrated models are kept on disk
//    (JSON, keyed by subject, seed and every setting that shapes them), so a sweep calibrates
//    each subject once; a model read back decides exactly as the one trained (tested);
//  * oracle: its twin (models/decoders/oracle_decoder.hpp), which reads the person's true state.
// Online, every recorded block is preprocessed by each family's streaming chain into its own
// ring buffer; decide() takes the last window and returns the decision and its delivery delay
// (the modelled processing time, or the oracle's latency).
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "eeg_synth/amplifier.hpp"
#include "engine/kernel/random.hpp"
#include "engine/run/decoding/calibration_cache.hpp"
#include "engine/run/decoding/calibration_session.hpp"
#include "engine/scenario/scenario_config.hpp"
#include "models/decoders/decoder.hpp"
#include "models/decoders/erp_evidence.hpp"
#include "models/decoders/oracle_decoder.hpp"
#include "models/decoders/preprocessor.hpp"

namespace bcisim::run {

// The calibrated real decoders of one subject.
struct CalibratedDecoders {
  std::map<scenario::rakshit2020::DecoderFamily, std::unique_ptr<decoders::Decoder>> by_family;
  std::map<scenario::rakshit2020::DecoderFamily, bool> from_cache;  // read from the cache (not trained now)
  // ERP families (p300, errp): the online operating point, a threshold on the decoder's score.
  // A decoder trained on windows that start at a crossing meets, online, ten windows a second
  // of which few hold an ERP where it was trained to see one; its offline decision rule
  // (score > 0, balanced classes) would fire on many of the others. The threshold is set on the
  // subject's calibration session: the score quantile that gives online.erp_false_positive_rate
  // false detections per independent window on the sliding windows (hop online.hop) away from
  // every crossing - the usual way an asynchronous ERP detector's operating point is chosen.
  std::map<scenario::rakshit2020::DecoderFamily, double> erp_threshold;
  // ERP families with online.erp_detection: accumulate: the evidence model fitted on the same
  // session (models/decoders/erp_evidence.hpp), its threshold at the same false-alarm rate.
  std::map<scenario::rakshit2020::DecoderFamily, decoders::ErpEvidenceModel> erp_evidence;
};

// A subject's decoder that could not be calibrated on its session: a singular covariance (a
// flat or duplicated channel), too few usable epochs, a model or threshold that is not finite.
// what() names the family ("mi decoder: csp: C_a + C_b is singular ..."). Nothing is cached;
// the closed loop reports the subject's calibration as failed and goes on with the next subject.
class CalibrationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A change a test makes to a subject's calibration recording before any decoder sees it (a
// duplicated channel, a NaN): issue 17's numerical faults. No scenario key reaches it, and the
// cache knows nothing of it (so a test that uses it calibrates without a cache).
using CalibrationRecordingFault = std::function<void(std::uint64_t subject, CalibrationRecording& recording)>;

// Calibrates (or reads from cache_dir when given) the decoders of `families` for subject
// `index`: the paper's pipeline, or the family's reference method when its source is
// reference (cached under its own name). cache_dir empty: no cache. Throws CalibrationFailure
// when a decoder cannot be calibrated on the subject's session.
CalibratedDecoders calibrate_online_decoders(const scenario::Scenario& scenario, std::uint64_t index,
                                             const std::vector<scenario::rakshit2020::DecoderFamily>& families, const std::filesystem::path& cache_dir,
                                             const CalibrationRecordingFault& fault = {});


struct OnlineDecision {
  decoders::Decision decision;
  double delay_s = 0.0;  // from the end of the window to the delivery of the decision
};

class OnlineDecoderBank {
 public:
  // real: the subject's calibrated decoders of the families whose source is real or reference
  // (scenario::rakshit2020::decoder_source); the bank keeps a reference, so `real` must outlive it.
  OnlineDecoderBank(const scenario::Scenario& scenario, const std::vector<scenario::rakshit2020::DecoderFamily>& families,
                    const CalibratedDecoders* real);

  // A new block of the recording (recorded channels x n, uV), in order.
  void push(const Eigen::Ref<const Eigen::MatrixXd>& block);

  // The family's decision on the window ending at the latest sample. true_label is the person's
  // state (for the oracle twin only; the real decoders never see it). nullopt until a whole
  // window has been recorded. A window holding a NaN or an infinity gives a decision with
  // decision.rejected set (label 0, score 0; decoders::Decision): the streaming filters carry
  // such a sample on in their state, so every later window of the family is rejected too, and
  // the closed loop ends the trial as failed ("non-finite EEG reached the <family> decoder").
  std::optional<OnlineDecision> decide(scenario::rakshit2020::DecoderFamily family, int true_label, kernel::RandomStream& rng);

  // Whether `family` is decoded by its real decoder (else by its oracle twin).
  bool real(scenario::rakshit2020::DecoderFamily family) const { return streams_.at(family).decoder != nullptr; }

 private:
  struct Stream {
    const decoders::Decoder* decoder = nullptr;      // real
    std::optional<decoders::OracleDecoder> oracle;   // oracle
    std::optional<double> erp_threshold;             // real ERP decoders: the online operating point
    std::optional<decoders::ErpEvidenceAccumulator> evidence;  // erp_detection: accumulate
    std::int64_t last_decision_sample = -1;          // the evidence restarts after a pause in listening
    std::unique_ptr<decoders::StreamPreprocessor> preprocessor;
    std::unique_ptr<eeg::Amplifier> ring;            // the preprocessed stream (a ring buffer)
    Eigen::MatrixXd scratch;                         // preprocessed block
    Eigen::MatrixXd window;                          // decoder channels x window samples
  };
  std::int64_t window_samples_ = 0;
  std::int64_t hop_samples_ = 1;
  std::vector<std::string> recorded_channels_;
  std::map<scenario::rakshit2020::DecoderFamily, Stream> streams_;
};

}  // namespace bcisim::run
