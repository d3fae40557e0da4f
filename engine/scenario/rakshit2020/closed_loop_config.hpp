#pragma once
// The closed loop of Rakshit 2020 (Sections II, IV, VII): the tasks, the simulated person, the
// controller and the online decoding. Each struct is one scenario section.
#include <array>
#include <stdexcept>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/scenario/schema.hpp"

namespace bcisim::scenario::rakshit2020 {

// ---- task -----------------------------------------------------------------------------------
struct TaskConfig {
  std::int64_t trials = 10;                        // per subject: 10 x 10 = the paper's 100 sessions
  std::vector<std::string> links{"1", "2", "3"};  // driven links that get a target
  double move_min = 10.0;                          // deg
  double move_max = 30.0;                          // deg
  double tolerance_pct = 2.0;
  double movement_time_limit = 60.0;               // s
  double settle_hold = 2.0;                        // s after the stop
  bool operator==(const TaskConfig&) const = default;
};

inline constexpr std::array<std::string_view, 3> kLinkChoices{"1", "2", "3"};

template <class V>
void visit_fields(V& v, TaskConfig& c) {
  v.integer("trials", c.trials, {.min = 1, .max = 100000, .doc = "Trials per subject (Table IX: 100 online sessions over 10 subjects)"});
  v.string_list("links", c.links,
                {.choices = kLinkChoices, .unique = true, .min_size = 1,
                 .doc = "Links that get a target in every trial (the fixed order of the MI+ErrP baseline is this list's order)"});
  v.number("move_min", c.move_min, {.unit = "deg", .min = 0.5, .max = 90, .doc = "Smallest commanded move of a link (target - start)"});
  v.number("move_max", c.move_max, {.unit = "deg", .min = 0.5, .max = 90, .doc = "Largest commanded move; each move is uniform in [move_min, move_max] with a random sign"});
  v.number("tolerance_pct", c.tolerance_pct, {.min = 0, .min_exclusive = true, .max = 50, .doc = "Settling band and success tolerance, % of the move (Section VII: 2 %)"});
  v.number("movement_time_limit", c.movement_time_limit,
           {.unit = "s", .min = 1, .max = 3600, .doc = "A movement not finished this long after its motion start is stopped and unsuccessful"});
  v.number("settle_hold", c.settle_hold, {.unit = "s", .min = 0, .max = 60, .doc = "Time the link is watched after the controller stops it, before the final error is read"});
}

// ---- person ---------------------------------------------------------------------------------
enum class LinkSelection { kLargestError, kFixedOrder };
inline constexpr std::array<EnumChoice<LinkSelection>, 2> kLinkSelectionChoices{{
    {LinkSelection::kLargestError, "largest_error", "the person picks the link with the largest remaining error (Section II.A, dynamic selection)"},
    {LinkSelection::kFixedOrder, "fixed_order", "task.links in order (the MI+ErrP baseline)"},
}};
inline constexpr std::array<std::string_view, 2> kCrossingErpChoices{"p300", "errp"};

struct PersonConfig {
  LinkSelection link_selection = LinkSelection::kLargestError;
  double gaze_shift = 0.5;               // s
  double gaze_timeout = 10.0;            // s
  double selection_reaction = 0.4;       // s
  double mi_timeout = 10.0;              // s
  double motion_reaction = 0.3;          // s
  double perceptual_delay = 0.0;         // s
  double perceptual_threshold = 0.5;     // deg
  double done_threshold = 1.0;           // deg
  std::vector<std::string> crossing_erps{"p300"};
  bool operator==(const PersonConfig&) const = default;
};

template <class V>
void visit_fields(V& v, PersonConfig& c) {
  v.enumeration("link_selection", c.link_selection, {.choices = kLinkSelectionChoices, .doc = "How the person chooses the next link"});
  v.number("gaze_shift", c.gaze_shift, {.unit = "s", .min = 0, .max = 10, .doc = "From deciding on a link to gazing at its LED (ITR's gaze shift)"});
  v.number("gaze_timeout", c.gaze_timeout, {.unit = "s", .min = 0.5, .max = 600, .doc = "The person gives the link up if no selection arrives in this time"});
  v.number("selection_reaction", c.selection_reaction,
           {.unit = "s", .min = 0, .max = 10, .doc = "From the selected link's highlight (Section V.B) to the start of motor imagery"});
  v.number("mi_timeout", c.mi_timeout, {.unit = "s", .min = 0.5, .max = 600, .doc = "The person stops imagining if the link has not moved in this time"});
  v.number("motion_reaction", c.motion_reaction, {.unit = "s", .min = 0, .max = 10, .doc = "From seeing the link move to stopping motor imagery (MI is performed once, Section VIII)"});
  v.number("perceptual_delay", c.perceptual_delay,
           {.unit = "s", .min = 0, .max = 2,
            .doc = "From the link passing the perceptual threshold to the oddball's onset for the ERP (eeg_synth's P300 latency "
                   "is counted from that onset)"});
  v.number("perceptual_threshold", c.perceptual_threshold,
           {.unit = "deg", .min = 0, .max = 20, .doc = "A crossing is seen once the link is this far past its target"});
  v.number("done_threshold", c.done_threshold,
           {.unit = "deg", .min = 0, .max = 20, .doc = "The person considers a link on target when its error is below this (no further selection)"});
  v.string_list("crossing_erps", c.crossing_erps,
                {.choices = kCrossingErpChoices, .unique = true, .min_size = 1,
                 .doc = "ERPs a perceived crossing elicits, in the calibration session and online (p300: the oddball of paper 1; "
                        "errp: the observed error of their ref. [14])"});
}

// ---- controller -----------------------------------------------------------------------------
enum class ControlStrategy { kP300Reversal, kMiOnly, kMiErrp };
inline constexpr std::array<EnumChoice<ControlStrategy>, 3> kStrategyChoices{{
    {ControlStrategy::kP300Reversal, "p300_reversal", "the proposed scheme (Section II.C, eq. (11))"},
    {ControlStrategy::kMiOnly, "mi_only", "open loop, motion while MI is decoded"},
    {ControlStrategy::kMiErrp, "mi_errp", "fixed link order, stop at the ErrP and turn back by errp_offset (their ref. [14], Table XI)"},
}};
enum class DecayMode { kContinuous, kPerCrossing };
inline constexpr std::array<EnumChoice<DecayMode>, 2> kDecayChoices{{
    {DecayMode::kContinuous, "continuous", "V = s v0 exp(-lambda (t - t0)) throughout (default)"},
    {DecayMode::kPerCrossing, "per_crossing", "the speed drops by exp(-lambda dT) only at each reversal, constant in between"},
}};

// How the controller's voltage reaches the motors (arm::VoltageHold, models/arm/arm_plant.hpp).
enum class VoltageOutput { kContinuous, kSampled };
inline constexpr std::array<EnumChoice<VoltageOutput>, 2> kVoltageOutputChoices{{
    {VoltageOutput::kContinuous, "continuous",
     "eq. (11) handed to the motors as the function of time it is, s v0 exp(-lambda (t - t0)) (the motor's CVODE integrates it "
     "exactly, without restarting at every tick), a reversal or pause taking effect at the next plant.communication_step; the stop "
     "test stays at the control ticks (default)"},
    {VoltageOutput::kSampled, "sampled",
     "a digital controller's DAC: the voltage of each control tick held over controller.control_period (a staircase; every tick "
     "restarts the motor's solver)"},
}};

struct ControllerConfig {
  ControlStrategy strategy = ControlStrategy::kP300Reversal;
  double v0 = 4.0;                 // V
  double lambda = 0.5;             // 1/s
  double epsilon = 0.1;            // V
  DecayMode decay = DecayMode::kContinuous;
  double per_crossing_dt = 0.0;    // s
  double reversal_pause = 0.0;     // s
  double mi_only_voltage = 2.0;    // V
  double errp_voltage = 2.0;       // V
  double errp_offset = 5.0;        // deg
  double control_period = 0.01;    // s
  VoltageOutput voltage_output = VoltageOutput::kContinuous;
  bool operator==(const ControllerConfig&) const = default;
};

template <class V>
void visit_fields(V& v, ControllerConfig& c) {
  v.enumeration("strategy", c.strategy, {.choices = kStrategyChoices, .doc = "The controller of the closed loop (Table IX's three schemes)"});
  v.number("v0", c.v0, {.unit = "V", .min = 0, .min_exclusive = true, .max = 24,
                        .doc = "Start-up armature voltage v0 = K of eq. (11)/(19) (stable loop for K < 4.11, Section IV)"});
  v.number("lambda", c.lambda, {.unit = "1/s", .min = 0, .min_exclusive = true, .max = 100, .doc = "Decay factor lambda of eq. (11) (Table X: 0.1, 0.5, 1)"});
  v.number("epsilon", c.epsilon, {.unit = "V", .min = 0, .min_exclusive = true, .max = 24,
                                  .doc = "The link stops once v0 exp(-lambda (t - t0)) falls below this (pseudo-code: lower limit of the speed)"});
  v.enumeration("decay", c.decay, {.choices = kDecayChoices, .doc = "How eq. (11)'s voltage decays"});
  v.number("per_crossing_dt", c.per_crossing_dt,
           {.unit = "s", .min = 0, .max = 100,
            .doc = "decay: per_crossing only: 0 drops the speed by exp(-lambda dT) with dT the time since the last reversal; "
                   "> 0 fixes dT (eq. (14)-(17) take T_{i+1} = T_i + dT with dT = 1 s)"});
  v.number("reversal_pause", c.reversal_pause, {.unit = "s", .min = 0, .max = 10, .doc = "The link stops this long at each reversal (pseudo-code step 5, 'stop it temporarily')"});
  v.number("mi_only_voltage", c.mi_only_voltage, {.unit = "V", .min = 0, .min_exclusive = true, .max = 24, .doc = "Constant armature voltage of the MI-only baseline while MI is decoded"});
  v.number("errp_voltage", c.errp_voltage, {.unit = "V", .min = 0, .min_exclusive = true, .max = 24, .doc = "Constant armature voltage of the MI+ErrP baseline (Section VII: a moderate speed)"});
  v.number("errp_offset", c.errp_offset, {.unit = "deg", .min = 0, .max = 45, .doc = "Fixed corrective turn back after the ErrP (their ref. [14])"});
  v.number("control_period", c.control_period,
           {.unit = "s", .min = 1e-4, .max = 1,
            .doc = "The controller runs at this period (its stop tests, the person's perception and the movement samples); its voltage is "
                   "held in between unless voltage_output is continuous"});
  v.enumeration("voltage_output", c.voltage_output,
                {.choices = kVoltageOutputChoices,
                 .doc = "How the proposed controller's eq. (11) voltage reaches the motors (the baselines' voltages are piecewise constant "
                        "either way)"});
}

// ---- online decoding ------------------------------------------------------------------------
// The decoder families of the closed loop, named as in the scenario keys (ssvep_source, mi_oracle, ...).
enum class DecoderFamily { kSsvep, kMi, kP300, kErrp };
inline constexpr std::array<DecoderFamily, 4> kDecoderFamilies{DecoderFamily::kSsvep, DecoderFamily::kMi, DecoderFamily::kP300,
                                                               DecoderFamily::kErrp};
constexpr std::string_view to_string(DecoderFamily f) {
  switch (f) {
    case DecoderFamily::kSsvep: return "ssvep";
    case DecoderFamily::kMi: return "mi";
    case DecoderFamily::kP300: return "p300";
    case DecoderFamily::kErrp: return "errp";
  }
  return "?";
}

// The family of a name as scenario lists write it (evaluation.decoders, person.crossing_erps):
// the lists' own choices guarantee a known name (std::invalid_argument otherwise).
inline DecoderFamily decoder_family_named(std::string_view name) {
  for (const DecoderFamily f : kDecoderFamilies)
    if (to_string(f) == name) return f;
  throw std::invalid_argument("unknown decoder family " + std::string(name));
}

// Where a decoder's decisions come from.
enum class DecoderSource { kReal, kOracle, kReference, kStrongest, kDefault /* per-family override only: online.source */ };
inline constexpr std::array<EnumChoice<DecoderSource>, 4> kDecoderSourceChoices{{
    {DecoderSource::kReal, "real", "the decoders of Section III calibrated per subject on a simulated calibration session"},
    {DecoderSource::kOracle, "oracle", "their oracle twins (the *_oracle sections), which read the person's true state"},
    {DecoderSource::kReference, "reference",
     "the field-standard methods of `bcisim evaluate`'s reference table (not the paper's; which one per family: "
     "online.ssvep_reference, online.mi_reference, online.p300_reference, online.errp_reference, by default CCA + LDA, CSP + LDA and "
     "the ERP waveform + shrinkage LDA for the P300 and the ErrP), calibrated the same way"},
    {DecoderSource::kStrongest, "strongest",
     "the strongest published method bcisim has for the family, calibrated the same way: SSVEP, filter-bank CCA + LDA (Chen et al. "
     "2015); MI, the Riemannian tangent space + logistic regression (Barachant et al. 2013); P300, xDAWN + shrinkage LDA (Rivet et al. "
     "2009; its reference when the nine electrodes are not all recorded); the ErrP, xDAWN + shrinkage LDA on its band (its reference "
     "without Fz FCz C3 C4 Cz P3 P4 Pz O1 O2)"},
}};
inline constexpr std::array<EnumChoice<DecoderSource>, 5> kDecoderOverrideChoices{{
    {DecoderSource::kDefault, "default", "online.source"},
    {DecoderSource::kReal, "real", "the paper's decoder"},
    {DecoderSource::kOracle, "oracle", "its oracle twin"},
    {DecoderSource::kReference, "reference", "the reference method"},
    {DecoderSource::kStrongest, "strongest", "the strongest method bcisim has"},
}};
constexpr std::string_view to_string(DecoderSource s) {
  for (const auto& c : kDecoderOverrideChoices)
    if (c.value == s) return c.name;
  return "?";
}

struct OracleTwinConfig {
  double accuracy = 1.0;
  double false_positive_rate = 0.0;
  double latency = 0.1;     // s
  bool operator==(const OracleTwinConfig&) const = default;
};

template <class V>
void visit_fields(V& v, OracleTwinConfig& c) {
  v.number("accuracy", c.accuracy, {.min = 0, .max = 1, .doc = "P(right decision | signal present)"});
  v.number("false_positive_rate", c.false_positive_rate, {.min = 0, .max = 1, .doc = "P(a detection | signal absent) per independent window of online.window (Table V's FPR); each hop's decision uses 1 - (1 - fpr)^(hop/window)"});
  v.number("latency", c.latency, {.unit = "s", .min = 0, .max = 10, .doc = "Delivery of the decision after the end of its window"});
}

// How a real ERP decoder's scores on the overlapping windows become detections.
enum class ErpDetection { kThreshold, kAccumulate };
inline constexpr std::array<EnumChoice<ErpDetection>, 2> kErpDetectionChoices{{
    {ErpDetection::kThreshold, "threshold",
     "each window alone: a detection when its score exceeds the operating point set for online.erp_false_positive_rate"},
    {ErpDetection::kAccumulate, "accumulate",
     "evidence accumulated over the overlapping windows (a CUSUM of the scores' log-likelihood ratio, "
     "models/decoders/erp_evidence.hpp), its threshold set on the calibration session for the same false-alarm rate"},
}};

// Which reference method `reference` means, per family (the keys of the decoder catalogue's
// references, engine/run/decoding/decoder_catalog.cpp).
inline constexpr std::array<std::string_view, 3> kSsvepReferenceChoices{"cca", "fbcca", "trca"};
inline constexpr std::array<std::string_view, 3> kMiReferenceChoices{"csp", "mdm", "tangent_space"};
inline constexpr std::array<std::string_view, 3> kP300ReferenceChoices{"waveform", "xdawn", "xdawn_covariance"};
inline constexpr std::array<std::string_view, 3> kErrpReferenceChoices{"waveform", "xdawn", "xdawn_covariance"};

struct OnlineConfig {
  DecoderSource source = DecoderSource::kReal;
  DecoderSource ssvep_source = DecoderSource::kDefault;
  DecoderSource mi_source = DecoderSource::kDefault;
  DecoderSource p300_source = DecoderSource::kDefault;
  DecoderSource errp_source = DecoderSource::kDefault;
  double window = 1.0;              // s
  double hop = 0.1;                 // s
  std::int64_t ssvep_consecutive = 2;
  std::int64_t mi_consecutive = 2;
  double erp_refractory = 1.0;      // s
  double erp_window = 1.0;          // s
  double erp_false_positive_rate = 0.02;
  ErpDetection erp_detection = ErpDetection::kThreshold;
  std::string ssvep_reference = "cca";
  std::string mi_reference = "csp";
  std::string p300_reference = "waveform";
  std::string errp_reference = "waveform";
  bool cache = true;
  OracleTwinConfig ssvep_oracle;
  OracleTwinConfig mi_oracle;
  OracleTwinConfig p300_oracle;
  OracleTwinConfig errp_oracle;
  bool operator==(const OnlineConfig&) const = default;
};

template <class V>
void visit_fields(V& v, OnlineConfig& c) {
  v.enumeration("source", c.source, {.choices = kDecoderSourceChoices, .doc = "Where every decoder's decisions come from"});
  for (auto [key, value] : {std::pair<std::string_view, DecoderSource*>{"ssvep_source", &c.ssvep_source}, {"mi_source", &c.mi_source},
                             {"p300_source", &c.p300_source}, {"errp_source", &c.errp_source}}) {
    v.enumeration(key, *value, {.choices = kDecoderOverrideChoices, .doc = "This decoder's source"});
  }
  v.number("window", c.window, {.unit = "s", .min = 0.1, .max = 10, .doc = "Sliding window of every decoder (Section V.C: 1 s)"});
  v.number("hop", c.hop, {.unit = "s", .min = 0.005, .max = 10, .doc = "A decision of every decoder every hop"});
  v.integer("ssvep_consecutive", c.ssvep_consecutive, {.min = 1, .max = 100, .doc = "Equal consecutive SSVEP decisions that select a link"});
  v.integer("mi_consecutive", c.mi_consecutive, {.min = 1, .max = 100, .doc = "Equal consecutive MI decisions that start the motion"});
  v.number("erp_refractory", c.erp_refractory,
           {.unit = "s", .min = 0, .max = 10, .doc = "After a P300/ErrP detection, further detections are ignored this long (overlapping windows see the same ERP)"});
  v.number("erp_window", c.erp_window,
           {.unit = "s", .min = 0.1, .max = 10, .doc = "A detection counts as true if it arrives within this time plus one decoder window and one hop after a seen crossing's ERP onset"});
  v.number("erp_false_positive_rate", c.erp_false_positive_rate,
           {.min = 0, .min_exclusive = true, .max = 1,
            .doc = "Real P300/ErrP decoders: the online operating point, set on the calibration session so that windows away from "
                   "any crossing give this rate of false detections per independent online.window (the offline rule, score > 0, "
                   "fires on many misaligned windows)"});
  v.enumeration("erp_detection", c.erp_detection,
                {.choices = kErpDetectionChoices,
                 .doc = "Real P300/ErrP decoders: a threshold on each window (default) or evidence accumulated over the overlapping "
                        "windows (a dynamic stopping rule), both at online.erp_false_positive_rate"});
  v.string("ssvep_reference", c.ssvep_reference,
           {.choices = kSsvepReferenceChoices,
            .doc = "The SSVEP decoder of source reference: CCA (3 harmonics) + LDA, FBCCA (5 sub-bands) + LDA or ensemble TRCA + LDA (both "
                   "need eeg.sampling_rate > 180 Hz; TRCA's templates hold the LED phase of the calibration epochs, which the sliding "
                   "windows do not keep)"});
  v.string("mi_reference", c.mi_reference,
           {.choices = kMiReferenceChoices, .doc = "The MI decoder of source reference: CSP + LDA on the whole window, Riemannian MDM or tangent space + LR"});
  v.string("p300_reference", c.p300_reference,
           {.choices = kP300ReferenceChoices,
            .doc = "The P300 decoder of source reference: ERP waveform + shrinkage LDA, xDAWN + shrinkage LDA or xDAWN covariances + "
                   "tangent space + LR (both xDAWN methods need Fz C3 C4 Cz P3 P4 Pz O1 O2 recorded)"});
  v.string("errp_reference", c.errp_reference,
           {.choices = kErrpReferenceChoices,
            .doc = "The ErrP decoder of source reference, on the ErrP's 1-10 Hz band: ERP waveform + shrinkage LDA (Fz FCz Cz), xDAWN + "
                   "shrinkage LDA or xDAWN covariances + tangent space + LR (both xDAWN methods need Fz FCz C3 C4 Cz P3 P4 Pz O1 O2 "
                   "recorded)"});
  v.boolean("cache", c.cache, {.doc = "Keep calibrated decoders on disk (results/.calibration_cache, by subject, seed and decoder settings)"});
  v.section("ssvep_oracle", c.ssvep_oracle, {.doc = "Oracle twin of the SSVEP decoder (source: oracle)."});
  v.section("mi_oracle", c.mi_oracle, {.doc = "Oracle twin of the MI decoder (source: oracle)."});
  v.section("p300_oracle", c.p300_oracle, {.doc = "Oracle twin of the P300 decoder (source: oracle)."});
  v.section("errp_oracle", c.errp_oracle, {.doc = "Oracle twin of the ErrP decoder (source: oracle)."});
}

// The source (real, oracle, reference or strongest; never kDefault) of one decoder family.
inline DecoderSource decoder_source(const OnlineConfig& c, DecoderFamily family) {
  const DecoderSource o = family == DecoderFamily::kSsvep ? c.ssvep_source
                          : family == DecoderFamily::kMi  ? c.mi_source
                          : family == DecoderFamily::kP300 ? c.p300_source
                                                           : c.errp_source;
  return o == DecoderSource::kDefault ? c.source : o;
}

}  // namespace bcisim::scenario::rakshit2020
