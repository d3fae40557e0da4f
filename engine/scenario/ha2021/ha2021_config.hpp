#pragma once
// The sections of the Ha et al. 2021 experiments (paper 2, the meal-assist robot): a scenario
// whose `experiment` is one of ha2021/* reads these at its top level beside the shared ones.
//   protocol:  the offline session of Section 2.1.2 (models/subject/ha2021/offline_protocol.hpp);
//   detectors: the three detectors of Section 2.1.4 (models/decoders/ha2021);
//   offline:   the offline evaluation of Section 3.1 (Tables 1 and 2);
//   meal:      the person and the meal cycle of the online system (Sections 3.2 and 4);
//   online:    the real-time detection (Section 2.2.2) and the detectors' oracle twins.
// Where the paper leaves a parameter open, the key says "our choice" and why.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/eeg_config.hpp"
#include "engine/scenario/schema.hpp"

namespace bcisim::scenario::ha2021 {

struct ProtocolConfig {
  std::int64_t trials = 6;
  std::vector<double> led_frequencies{7.4, 8.43, 9.8, 11.7, 13.7};
  double instruction = 3.0;
  double blink_window = 3.0;
  double gaze = 5.0;
  double chew = 5.0;
  double rest_between_trials = 10.0;
  double blink_start_min = 0.2;
  double blink_start_max = 1.0;
  double blink_spacing_min = 0.4;
  double blink_spacing_max = 0.6;
  double lead_in = 2.0;
  double tail = 1.0;
  bool spontaneous_blinks = true;
  bool operator==(const ProtocolConfig&) const = default;
};

template <class V>
void visit_fields(V& v, ProtocolConfig& c) {
  v.integer("trials", c.trials, {.min = 1, .max = 1000, .doc = "Trials of five cycles, one per LED in a drawn order (Section 2.1.2: 6, i.e. 30 cycles)"});
  v.number_list("led_frequencies", c.led_frequencies,
                {.unit = "Hz", .min = 1, .max = 100, .min_size = 5, .max_size = 5,
                 .doc = "The five LEDs of the tray: rice, side dishes 1-4 (Section 2.1.2: 7.4, 8.43, 9.8, 11.7, 13.7)"});
  v.number("instruction", c.instruction,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 60,
            .doc = "Each instruction slide (\"Do triple blinking\", the food's picture, \"Chew gum\"; Section 2.1.2: 3)"});
  v.number("blink_window", c.blink_window, {.unit = "s", .min = 0, .min_exclusive = true, .max = 60, .doc = "The triple blink is made within it (3)"});
  v.number("gaze", c.gaze, {.unit = "s", .min = 0, .min_exclusive = true, .max = 60, .doc = "Gaze at the shown food's LED (5)"});
  v.number("chew", c.chew, {.unit = "s", .min = 0, .min_exclusive = true, .max = 60, .doc = "Chewing gum (5)"});
  v.number("rest_between_trials", c.rest_between_trials, {.unit = "s", .min = 0, .max = 600, .doc = "Rest between trials (10)"});
  v.number("blink_start_min", c.blink_start_min,
           {.unit = "s", .min = 0, .max = 60,
            .doc = "The first blink's onset is uniform in [blink_start_min, blink_start_max] after the blink window opens (our choice; the paper is silent)"});
  v.number("blink_start_max", c.blink_start_max, {.unit = "s", .min = 0, .max = 60, .doc = "See blink_start_min"});
  v.number("blink_spacing_min", c.blink_spacing_min,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 10,
            .doc = "Blink onset-to-onset interval, uniform in [min, max] (our choice: a comfortable pace inside the detector's 0.3-0.8 s rule)"});
  v.number("blink_spacing_max", c.blink_spacing_max, {.unit = "s", .min = 0, .min_exclusive = true, .max = 10, .doc = "See blink_spacing_min"});
  v.number("lead_in", c.lead_in, {.unit = "s", .min = 0, .max = 600, .doc = "Recording before the first slide"});
  v.number("tail", c.tail, {.unit = "s", .min = 0, .max = 600, .doc = "Recording after the last slide"});
  v.boolean("spontaneous_blinks", c.spontaneous_blinks,
            {.doc = "The person also blinks spontaneously (at the subject's rate) through the session; the EB false positives of Table 2 come from these"});
}

struct EllipticConfig {
  std::int64_t order = 3;
  double passband_ripple = 1.0;
  double stopband_attenuation = 60.0;
  bool operator==(const EllipticConfig&) const = default;
};

template <class V>
void visit_fields(V& v, EllipticConfig& c) {
  v.integer("order", c.order,
            {.min = 1, .max = 10,
             .doc = "Prototype order N (a band-pass has 2N): the paper gives none; 3 as every bcisim decoder (our choice)"});
  v.number("passband_ripple", c.passband_ripple, {.unit = "dB", .min = 0, .min_exclusive = true, .max = 10, .doc = "Our choice (the paper gives none)"});
  v.number("stopband_attenuation", c.stopband_attenuation, {.unit = "dB", .min = 1, .max = 200, .doc = "Our choice (the paper gives none)"});
}

struct BlinkConfig {
  double low = 0.5;
  double high = 5.0;
  EllipticConfig filter;
  double threshold_fraction = 0.5;
  double min_interval = 0.3;
  double max_interval = 0.8;
  bool cwt_fallback = true;
  std::vector<double> cwt_scales{0.06, 0.09, 0.12, 0.15};
  bool operator==(const BlinkConfig&) const = default;
};

template <class V>
void visit_fields(V& v, BlinkConfig& c) {
  v.number("low", c.low, {.unit = "Hz", .min = 0, .min_exclusive = true, .max = 100, .doc = "FPz band-pass, lower edge (Section 2.1.4: 0.5)"});
  v.number("high", c.high, {.unit = "Hz", .min = 0, .min_exclusive = true, .max = 100, .doc = "Upper edge (5)"});
  v.section("filter", c.filter, {.doc = "The blink band-pass's elliptic design."});
  v.number("threshold_fraction", c.threshold_fraction,
           {.min = 0, .min_exclusive = true, .max = 1,
            .doc = "Peak threshold = this x the subject's mean calibration blink height (\"mean amplitude of each subject / 2\")"});
  v.number("min_interval", c.min_interval, {.unit = "s", .min = 0, .max = 10, .doc = "Peak-to-peak interval, exclusive lower bound (0.3)"});
  v.number("max_interval", c.max_interval, {.unit = "s", .min = 0, .max = 10, .doc = "Exclusive upper bound (0.8)"});
  v.boolean("cwt_fallback", c.cwt_fallback, {.doc = "Steps (3)-(4): when no triple blink is found, search again on a continuous-wavelet transform"});
  v.number_list("cwt_scales", c.cwt_scales,
                {.unit = "s", .min = 0.001, .max = 10, .min_size = 1, .max_size = 32,
                 .doc = "Mexican-hat scales averaged by the fallback (our choice: blinks of 0.15-0.375 s)"});
}

inline constexpr std::array<std::string_view, 3> kSsvepMethodChoices{"emsi", "msi", "cca"};

struct SsvepConfig {
  double low = 2.0;
  double high = 54.0;
  EllipticConfig filter;
  std::string method = "emsi";
  std::int64_t harmonics = 5;
  std::vector<std::string> channels{"O1", "Oz", "O2"};
  std::string reference_channel = "Cz";
  std::int64_t delay_samples = 1;
  bool operator==(const SsvepConfig&) const = default;
};

template <class V>
void visit_fields(V& v, SsvepConfig& c) {
  v.number("low", c.low, {.unit = "Hz", .min = 0, .min_exclusive = true, .max = 200, .doc = "Occipital band-pass, lower edge (Section 2.1.4: 2)"});
  v.number("high", c.high, {.unit = "Hz", .min = 0, .min_exclusive = true, .max = 200, .doc = "Upper edge (54)"});
  v.section("filter", c.filter, {.doc = "The SSVEP band-pass's elliptic design."});
  v.string("method", c.method,
           {.choices = kSsvepMethodChoices,
            .doc = "emsi: the paper's (Zhang et al. 2017, ref. [21]); msi and cca: the field's reference methods on the same windows"});
  v.integer("harmonics", c.harmonics, {.min = 1, .max = 10, .doc = "Reference harmonics Nh (our choice: 5, as the authors' public EMSI code)"});
  v.string_list("channels", c.channels,
                {.choices = kChannelChoices, .unique = true, .min_size = 1, .max_size = 16, .doc = "SSVEP channels (Section 2.1.4: O1, Oz, O2; Table 1 also Oz alone)"});
  v.string("reference_channel", c.reference_channel, {.doc = "Subtracted from every SSVEP channel (Section 2.1.4: Cz); empty: none"});
  v.integer("delay_samples", c.delay_samples, {.min = 1, .max = 64, .doc = "EMSI time-delay embedding tau (our choice: 1, Zhang 2017)"});
}

struct EmgConfig {
  double highpass = 0.5;
  EllipticConfig filter;
  std::vector<std::string> channels{"T7", "T8"};
  double first_average = 0.005;
  double second_average = 0.5;
  double threshold_fraction = 0.5;
  double min_active = 2.0;
  bool operator==(const EmgConfig&) const = default;
};

template <class V>
void visit_fields(V& v, EmgConfig& c) {
  v.number("highpass", c.highpass, {.unit = "Hz", .min = 0, .min_exclusive = true, .max = 100, .doc = "Temporal high-pass (Section 2.1.4: 0.5)"});
  v.section("filter", c.filter, {.doc = "The EMG high-pass's elliptic design."});
  v.string_list("channels", c.channels, {.choices = kChannelChoices, .unique = true, .min_size = 1, .max_size = 8, .doc = "EMG channels (Section 2.1.4: T7, T8)"});
  v.number("first_average", c.first_average,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 10, .doc = "Moving average of |x|, step (1) (our choice: 5 ms; see chew_detector.hpp)"});
  v.number("second_average", c.second_average,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 10, .doc = "Moving average of |dx/dt|, step (3) (our choice: 0.5 s, about one chewing cycle)"});
  v.number("threshold_fraction", c.threshold_fraction,
           {.min = 0, .min_exclusive = true, .max = 10, .doc = "Sample threshold = this x the subject's median chewing envelope (50 %)"});
  v.number("min_active", c.min_active, {.unit = "s", .min = 0, .min_exclusive = true, .max = 60, .doc = "Detected when more than this many seconds of samples qualify (2 s = 1024 at 512 Hz)"});
}

struct DetectorsConfig {
  BlinkConfig blink;
  SsvepConfig ssvep;
  EmgConfig emg;
  bool operator==(const DetectorsConfig&) const = default;
};

template <class V>
void visit_fields(V& v, DetectorsConfig& c) {
  v.section("blink", c.blink, {.doc = "The triple eye-blink detector on FPz (Section 2.1.4)."});
  v.section("ssvep", c.ssvep, {.doc = "The SSVEP detector (Section 2.1.4)."});
  v.section("emg", c.emg, {.doc = "The chewing EMG detector (Section 2.1.4)."});
}

struct OfflineConfig {
  std::vector<double> ssvep_epochs{3.0, 4.0};
  std::vector<std::string> ssvep_single_channel{"Oz"};
  double fpr_hop = 1.0;
  bool operator==(const OfflineConfig&) const = default;
};

template <class V>
void visit_fields(V& v, OfflineConfig& c) {
  v.number_list("ssvep_epochs", c.ssvep_epochs,
                {.unit = "s", .min = 0.5, .max = 60, .min_size = 1, .max_size = 16,
                 .doc = "Epoch lengths of Table 1, each from the gaze onset (3 and 4 s)"});
  v.string_list("ssvep_single_channel", c.ssvep_single_channel,
                {.choices = kChannelChoices, .unique = true, .min_size = 1, .max_size = 16,
                 .doc = "Table 1's fewer-channel condition (Oz), evaluated beside detectors.ssvep.channels"});
  v.number("fpr_hop", c.fpr_hop,
           {.unit = "s", .min = 0.01, .max = 60,
            .doc = "False positives (Table 2): the blink and chew detectors slide over the whole session by this hop; a detection whose "
                   "window overlaps no cued blink (chew) window is a false positive, overlapping detections counting once"});
}

// ---- The online meal (`ha2021/meal`, Section 3.2) -------------------------------------------------

inline constexpr std::array<std::string_view, 2> kFoodChoiceChoices{"random", "in_turn"};
inline constexpr std::array<std::string_view, 2> kVoltageHoldChoices{"ramp", "zero_order"};

struct MealConfig {
  std::int64_t meals = 5;
  std::string food_choice = "random";
  double reaction = 1.0;
  double pause_between_meals = 20.0;
  double blink_retry = 5.0;
  double leds_on = 6.0;
  double gaze_delay = 0.5;
  double chew_delay = 0.5;
  double chew_min = 6.0;
  double chew_max = 12.0;
  double spontaneous_chews = 0.5;
  double spontaneous_chew_duration = 2.0;
  double no_emg_end = 10.0;
  std::int64_t emg_in_a_row = 3;
  double speed_fraction = 0.5;
  double settle = 0.3;
  double meal_time_limit = 180.0;
  std::string voltage_hold = "ramp";
  bool operator==(const MealConfig&) const = default;
};

template <class V>
void visit_fields(V& v, MealConfig& c) {
  v.integer("meals", c.meals, {.min = 1, .max = 1000, .doc = "Meal cycles per subject (Section 3.2: a single cycle is steps 1-6)"});
  v.string("food_choice", c.food_choice,
           {.choices = kFoodChoiceChoices,
            .doc = "The food the person wants each meal: random (uniform, from his own stream) or in_turn (rice, then side dishes 1-4)"});
  v.number("reaction", c.reaction,
           {.unit = "s", .min = 0, .max = 60, .doc = "From seeing the system ready to the first of his three blinks (our choice; the paper is silent)"});
  v.number("pause_between_meals", c.pause_between_meals,
           {.unit = "s", .min = 0, .max = 3600,
            .doc = "He wants the next meal this long after the spoon returned (our choice); the system listens for EBs meanwhile"});
  v.number("blink_retry", c.blink_retry,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 600, .doc = "He blinks three times again this long after his last blink if the LEDs did not come on"});
  v.number("leds_on", c.leds_on,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 60,
            .doc = "The five LEDs flicker this long (Section 3.2 (2)); the SSVEP decision is on the last 4 s window inside it (our choice)"});
  v.number("gaze_delay", c.gaze_delay, {.unit = "s", .min = 0, .max = 60, .doc = "From the LEDs on to his gaze at his food's LED (our choice)"});
  v.number("chew_delay", c.chew_delay, {.unit = "s", .min = 0, .max = 60, .doc = "From the spoon at his mouth to chewing (our choice)"});
  v.number("chew_min", c.chew_min, {.unit = "s", .min = 0, .min_exclusive = true, .max = 600, .doc = "Chewing a morsel lasts uniform [chew_min, chew_max] (our choice)"});
  v.number("chew_max", c.chew_max, {.unit = "s", .min = 0, .min_exclusive = true, .max = 600, .doc = "See chew_min"});
  v.number("spontaneous_chews", c.spontaneous_chews,
           {.unit = "1/min", .min = 0, .max = 60, .doc = "Chewing when he should not (Poisson, while not eating; our choice)"});
  v.number("spontaneous_chew_duration", c.spontaneous_chew_duration,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 60, .doc = "Length of each spontaneous chewing episode"});
  v.number("no_emg_end", c.no_emg_end,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 600, .doc = "The meal ends this long after the last counted chewing (Section 3.2 (5): 10)"});
  v.integer("emg_in_a_row", c.emg_in_a_row, {.min = 1, .max = 100, .doc = "EMG detections in a row that count as chewing (Section 4: three)"});
  v.number("speed_fraction", c.speed_fraction,
           {.min = 0, .min_exclusive = true, .max = 1, .doc = "Planning speed of each move = this x the URDF speed limit of each joint (our choice)"});
  v.number("settle", c.settle, {.unit = "s", .min = 0, .max = 10, .doc = "Each move's goal is held this long before the next move"});
  v.number("meal_time_limit", c.meal_time_limit,
           {.unit = "s", .min = 1, .max = 36000, .doc = "A meal cycle not over after this long (from the system ready) is a failed meal"});
  v.string("voltage_hold", c.voltage_hold,
           {.choices = kVoltageHoldChoices,
            .doc = "How the joint servo's voltages, new at every 1 ms tick, reach the motors: ramp, a causal first-order hold from the "
                   "previous tick's (half a tick later on average; the motors' CVODE keeps its history), or zero_order, held (every tick "
                   "restarts the seven motors' solvers, several times slower) (models/arm/arm_plant.hpp, VoltageHold)"});
}

struct OracleTwinConfig {
  double accuracy = 1.0;
  double false_positives = 0.0;
  double latency = 0.1;
  bool operator==(const OracleTwinConfig&) const = default;
};

template <class V>
void visit_fields(V& v, OracleTwinConfig& c) {
  v.number("accuracy", c.accuracy, {.min = 0, .max = 1, .doc = "P(the right decision | the person's state is present)"});
  v.number("false_positives", c.false_positives, {.unit = "1/min", .min = 0, .max = 60, .doc = "Detections without the state, per minute of listening"});
  v.number("latency", c.latency, {.unit = "s", .min = 0, .max = 10, .doc = "Delivery after the window ends"});
}

inline constexpr std::array<std::string_view, 2> kOnlineSourceChoices{"real", "oracle"};

struct OnlineConfig {
  double window = 4.0;
  double hop = 1.0;
  std::string source = "real";
  std::vector<double> acquisition_band{0.5, 55.0};
  OracleTwinConfig blink_oracle{0.95, 0.1, 0.1};
  OracleTwinConfig ssvep_oracle{0.83, 0.0, 0.1};
  OracleTwinConfig emg_oracle{0.97, 0.08, 0.1};
  bool operator==(const OnlineConfig&) const = default;
};

template <class V>
void visit_fields(V& v, OnlineConfig& c) {
  v.number("window", c.window, {.unit = "s", .min = 0.5, .max = 60, .doc = "Every detector's window (Section 2.2.2: 4)"});
  v.number("hop", c.hop, {.unit = "s", .min = 0.01, .max = 60, .doc = "The windows slide by this (Section 2.2.2: 1)"});
  v.string("source", c.source,
           {.choices = kOnlineSourceChoices,
            .doc = "real: the three detectors, calibrated per subject on a simulated offline session at eeg.sampling_rate; oracle: their twins"});
  v.number_list("acquisition_band", c.acquisition_band,
                {.unit = "Hz", .min = 0, .min_exclusive = true, .max = 1000, .max_size = 2,
                 .doc = "Section 2.2.2: the real-time system's shared elliptic band-pass (0.5-55 Hz), causal, before each detector's own "
                        "chain (our reading of \"algorithms identical to the experiment\": the detectors keep their filters too); [] = none"});
  v.section("blink_oracle", c.blink_oracle, {.doc = "The EB detector's twin (defaults: Table 2's 94.67 %, 0.11/min)."});
  v.section("ssvep_oracle", c.ssvep_oracle, {.doc = "The SSVEP detector's twin (Table 1: 83.33 %); a miss is a wrong LED (it always picks one)."});
  v.section("emg_oracle", c.emg_oracle, {.doc = "The EMG detector's twin (Table 2: 97.33 %, 0.08/min)."});
}

struct Sections {
  ProtocolConfig protocol;
  DetectorsConfig detectors;
  OfflineConfig offline;
  MealConfig meal;
  OnlineConfig online;
  bool operator==(const Sections&) const = default;
};

template <class V>
void visit_fields(V& v, Sections& c) {
  v.section("protocol", c.protocol, {.doc = "The offline session of Ha 2021, Section 2.1.2 (the `ha2021/synth` and `ha2021/offline` experiments)."});
  v.section("detectors", c.detectors, {.doc = "The three detectors of Ha 2021, Section 2.1.4 (models/decoders/ha2021)."});
  v.section("offline", c.offline, {.doc = "The `ha2021/offline` evaluation (Section 3.1, Tables 1 and 2)."});
  v.section("meal", c.meal, {.doc = "The person and the meal cycle of the `ha2021/meal` experiment (Sections 3.2, 4)."});
  v.section("online", c.online, {.doc = "The real-time detection of `ha2021/meal` (Section 2.2.2: 4 s windows sliding by 1 s)."});
}

}  // namespace bcisim::scenario::ha2021
