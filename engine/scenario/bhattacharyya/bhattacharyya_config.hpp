#pragma once
// The sections of the Bhattacharyya, Konar, Tibarewala experiments (paper 3, the energy-optimal
// trajectory planner driven by six-class motor imagery): a scenario whose `experiment` is one of
// bhattacharyya/* reads these at its top level beside the shared ones.
//   protocol: the training sessions of Section 3.2 (models/subject/bhattacharyya/training_protocol.hpp);
//   decoder:  the wavelet-energy features and the two-level classifier tree of Section 3.3
//             (models/decoders/bhattacharyya);
//   offline:  the offline evaluation of Section 4.1 (Table 2, the Friedman test of eq. 14).
// Where the paper leaves a parameter open, the key says "our choice" and why.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/eeg_config.hpp"
#include "engine/scenario/schema.hpp"

namespace bcisim::scenario::bhattacharyya {

struct ProtocolConfig {
  std::int64_t sessions = 3;
  std::int64_t trials_per_session = 60;
  double blank = 2.0;
  double fixation = 1.0;
  double imagery = 4.0;
  double lead_in = 2.0;
  double tail = 1.0;
  bool spontaneous_blinks = true;
  bool operator==(const ProtocolConfig&) const = default;
};

template <class V>
void visit_fields(V& v, ProtocolConfig& c) {
  v.integer("sessions", c.sessions, {.min = 1, .max = 20, .doc = "Training sessions per subject, one recording each (Section 3.2: 3, the same day)"});
  v.integer("trials_per_session", c.trials_per_session,
            {.min = 6, .max = 600,
             .doc = "Trials per session (Section 3.2: 60); the six movements equally often (a multiple of 6), in a drawn order"});
  v.number("blank", c.blank, {.unit = "s", .min = 0, .min_exclusive = true, .max = 60, .doc = "Blank screen at the start of each trial (Fig. 3: 2)"});
  v.number("fixation", c.fixation,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 60, .doc = "Fixation cross from 2 s until the instruction at 3 s (Fig. 3: 1)"});
  v.number("imagery", c.imagery,
           {.unit = "s", .min = 0.5, .max = 60,
            .doc = "Imagery of the instructed movement \"until the display is blank again\" (our choice: 4; the paper gives no length)"});
  v.number("lead_in", c.lead_in, {.unit = "s", .min = 0, .max = 600, .doc = "Recording before the first trial (filters settle)"});
  v.number("tail", c.tail, {.unit = "s", .min = 0, .max = 600, .doc = "Recording after the last trial"});
  v.boolean("spontaneous_blinks", c.spontaneous_blinks, {.doc = "The person blinks spontaneously (at the subject's rate) through the sessions"});
}

struct EllipticConfig {
  std::int64_t order = 7;
  double passband_ripple = 0.5;
  double stopband_attenuation = 50.0;
  bool operator==(const EllipticConfig&) const = default;
};

template <class V>
void visit_fields(V& v, EllipticConfig& c) {
  v.integer("order", c.order,
            {.min = 1, .max = 10,
             .doc = "Prototype order N; the band-pass has order 2N. Section 3.3's \"order 14\" is read as the band-pass's order "
                    "(MATLAB's ellip(7, Rp, Rs, [8 25]/(fs/2)) returns a 14th-order band-pass): N = 7"});
  v.number("passband_ripple", c.passband_ripple, {.unit = "dB", .min = 0, .min_exclusive = true, .max = 10, .doc = "Our choice (the paper gives none)"});
  v.number("stopband_attenuation", c.stopband_attenuation, {.unit = "dB", .min = 1, .max = 200, .doc = "Our choice (the paper gives none)"});
}

inline constexpr std::array<std::string_view, 3> kWaveletExtensionChoices{"symmetric", "periodization", "zero"};

struct DecoderConfig {
  std::vector<std::string> channels{"C3", "C4"};
  bool common_average_reference = true;
  double low = 8.0;
  double high = 25.0;
  EllipticConfig filter;
  std::int64_t wavelet_order = 4;
  std::int64_t levels = 4;
  std::vector<double> feature_levels{3.0, 4.0};
  std::string extension = "symmetric";
  double window = 0.5;
  std::string classifier = "gaussian_nb";
  std::string classifier_defaults = "matlab";
  std::string standardize = "svm";
  bool operator==(const DecoderConfig&) const = default;
};

inline constexpr std::array<std::string_view, 2> kClassifierDefaultsChoices{"matlab", "sklearn"};
inline constexpr std::array<std::string_view, 3> kStandardizeChoices{"svm", "all", "none"};

inline constexpr std::array<std::string_view, 6> kTable2ClassifierChoices{"gaussian_nb", "svc_linear", "svc", "svc_sigmoid", "knn", "lda"};

template <class V>
void visit_fields(V& v, DecoderConfig& c) {
  v.string_list("channels", c.channels,
                {.choices = kChannelChoices, .unique = true, .min_size = 1, .max_size = 19, .doc = "Feature channels (Section 3.3: C3 and C4)"});
  v.boolean("common_average_reference", c.common_average_reference, {.doc = "CAR over every recorded channel first (Section 3.3)"});
  v.number("low", c.low, {.unit = "Hz", .min = 0, .min_exclusive = true, .max = 200, .doc = "Elliptic band-pass, lower edge (Section 3.3: 8)"});
  v.number("high", c.high, {.unit = "Hz", .min = 0, .min_exclusive = true, .max = 200, .doc = "Upper edge (25)"});
  v.section("filter", c.filter, {.doc = "The band-pass's elliptic design."});
  v.integer("wavelet_order", c.wavelet_order, {.min = 1, .max = 8, .doc = "Daubechies wavelet dbN (Section 3.3: db4, 8 taps)"});
  v.integer("levels", c.levels,
            {.min = 1, .max = 12, .doc = "Decomposition levels (4: D3 and D4 need four; at 250 Hz and 125 samples, 4 is also pywt's dwt_max_level)"});
  v.number_list("feature_levels", c.feature_levels,
                {.min = 1, .max = 12, .min_size = 1, .max_size = 12,
                 .doc = "Detail levels whose percentage energy is a feature (Section 3.3: D3 15.6-31 Hz and D4 7.8-15.6 Hz at 250 Hz)"});
  v.string("extension", c.extension,
           {.choices = kWaveletExtensionChoices, .doc = "Signal extension at the window's edges (our choice: pywt's and MATLAB's default, symmetric)"});
  v.number("window", c.window,
           {.unit = "s", .min = 0.1, .max = 10, .doc = "Each feature vector's window (Section 3.2: 500 ms, 125 samples at 250 Hz), offline and online"});
  v.string("classifier", c.classifier,
           {.choices = kTable2ClassifierChoices,
            .doc = "Base classifier of the tree's one-versus-rest nodes for the online decoder (Section 4.1: NB, Table 2's best)"});
  v.string("classifier_defaults", c.classifier_defaults,
           {.choices = kClassifierDefaultsChoices,
            .doc = "The paper gives no classifier parameter and ran MATLAB 7.9: matlab = its defaults (svmtrain: box constraint 1, "
                   "rbf_sigma 1 i.e. gamma 0.5, mlp [1 -1] i.e. tanh(u.v - 1); knnclassify: k = 1); sklearn = scikit-learn's "
                   "(gamma 'scale', coef0 0, k = 5)"});
  v.string("standardize", c.standardize,
           {.choices = kStandardizeChoices,
            .doc = "Z-score each tree node's features on its training data: svm = for the three SVMs only (MATLAB 7.9's svmtrain "
                   "'autoscale' default), all = every classifier, none"});
}

struct OfflineConfig {
  std::vector<std::string> classifiers{"gaussian_nb", "svc_linear", "svc", "svc_sigmoid", "knn", "lda"};
  std::int64_t folds = 10;
  std::vector<double> imagery_span{0.5, 3.5};
  std::vector<double> rest_span{0.5, 2.0};
  bool operator==(const OfflineConfig&) const = default;
};

template <class V>
void visit_fields(V& v, OfflineConfig& c) {
  v.string_list("classifiers", c.classifiers,
                {.choices = kTable2ClassifierChoices, .unique = true, .min_size = 2, .max_size = 6,
                 .doc = "Table 2's columns: NB (gaussian_nb), SVM (svc_linear), RSVM (svc, RBF), MSVM (svc_sigmoid: MATLAB's 'mlp' kernel "
                        "tanh(u.v - 1)), kNN (knn), LDA (lda); at least two for the Friedman test"});
  v.integer("folds", c.folds, {.min = 2, .max = 100, .doc = "k of the k-fold cross-validation over the three sessions' trials (Section 4.1: 10)"});
  v.number_list("imagery_span", c.imagery_span,
                {.unit = "s", .min = 0, .max = 60, .min_size = 2, .max_size = 2,
                 .doc = "[start, end] after the instruction's onset cut into decoder.window windows, labelled with the movement "
                        "(our choice: from 0.5 s, past the reaction to the cue)"});
  v.number_list("rest_span", c.rest_span,
                {.unit = "s", .min = 0, .max = 60, .min_size = 2, .max_size = 2,
                 .doc = "[start, end] after the trial's onset (the blank screen) cut into windows labelled \"no movement\", "
                        "the tree's third class at the first level (our choice: the paper does not say where it came from; [0.5, 2] gives three "
                        "windows a trial, as many no-movement windows as left or right ones)"});
}

// ---- The planner (`bhattacharyya/planner`, Section 2 and Table 4) ------------------------------

inline constexpr std::array<std::string_view, 2> kEnergyModelChoices{"derived", "printed"};
enum class ZAxis { kUp, kDown };
inline constexpr std::array<EnumChoice<ZAxis>, 2> kZAxisChoices{{
    {ZAxis::kUp, "up", "+z points up: theta = 0 is the upper arm raised vertically (the ODE arm's convention)"},
    {ZAxis::kDown, "down", "+z points down: theta = 0 hangs the upper arm vertically (printed eq. (6)'s sign)"},
}};
inline constexpr std::array<std::string_view, 4> kOptimizerChoices{"de", "de_conventional", "pso", "iwo"};

struct ArmModelConfig {
  double upper_length = 0.30;
  double upper_mass = 2.0;
  double fore_length = 0.35;
  double fore_mass = 1.5;
  double base_height = 1.4315;
  ZAxis z_axis = ZAxis::kUp;
  bool operator==(const ArmModelConfig&) const = default;
};

template <class V>
void visit_fields(V& v, ArmModelConfig& c) {
  v.number("upper_length", c.upper_length,
           {.unit = "m", .min = 0, .min_exclusive = true, .max = 5,
            .doc = "L1 (the paper gives none; our choice, as robots/bhattacharyya_2dof.urdf: an adult upper arm, Winter 2009 Table 4.1)"});
  v.number("upper_mass", c.upper_mass, {.unit = "kg", .min = 0, .min_exclusive = true, .max = 100, .doc = "m1, a uniform rod (I_cm = m L^2 / 12)"});
  v.number("fore_length", c.fore_length, {.unit = "m", .min = 0, .min_exclusive = true, .max = 5, .doc = "L2, forearm and hand to the grip point"});
  v.number("fore_mass", c.fore_mass, {.unit = "kg", .min = 0, .min_exclusive = true, .max = 100, .doc = "m2"});
  v.number("base_height", c.base_height,
           {.unit = "m", .min = 0, .max = 10, .doc = "H of eq. (6): the shoulder above the ground, the zero of potential energy (Winter: 0.818 x 1.75 m)"});
  v.enumeration("z_axis", c.z_axis,
           {.choices = kZAxisChoices,
            .doc = "Which way eq. (1)'s +z points (the paper does not say): up = the ODE arm's (theta = 0 points up); printed eq. (6)'s "
                   "-g L1 cos(theta) term implies down. The derived energy model follows this key"});
}

struct DeConfig {
  std::int64_t population = 50;
  double scale_factor = 10.0;
  double conventional_scale_factor = 0.5;
  double crossover = 0.8;
  bool operator==(const DeConfig&) const = default;
};

template <class V>
void visit_fields(V& v, DeConfig& c) {
  v.integer("population", c.population, {.min = 4, .max = 10000, .doc = "NP (Section 2.2: 50; DE/rand/1 needs r1, r2, r3 and i distinct: at least 4)"});
  v.number("scale_factor", c.scale_factor,
           {.min = 0, .min_exclusive = true, .max = 100, .doc = "F of eq. (10) as printed (Section 2.2: 10, far outside the usual 0.4-1)"});
  v.number("conventional_scale_factor", c.conventional_scale_factor,
           {.min = 0, .min_exclusive = true, .max = 100, .doc = "F of the `de_conventional` run beside it (Storn and Price: 0.5)"});
  v.number("crossover", c.crossover, {.min = 0, .max = 1, .doc = "Cr of eq. (11) (Section 2.2: 0.8)"});
}

struct PsoConfig {
  std::int64_t swarm = 50;
  double inertia = 0.7298;
  double cognitive = 1.4962;
  double social = 1.4962;
  bool operator==(const PsoConfig&) const = default;
};

template <class V>
void visit_fields(V& v, PsoConfig& c) {
  v.integer("swarm", c.swarm, {.min = 2, .max = 10000, .doc = "Particles (our choice: 50, DE's population)"});
  v.number("inertia", c.inertia, {.min = 0, .max = 2, .doc = "w (Clerc's constriction: 0.7298)"});
  v.number("cognitive", c.cognitive, {.min = 0, .max = 5, .doc = "c1 (1.4962)"});
  v.number("social", c.social, {.min = 0, .max = 5, .doc = "c2 (1.4962)"});
}

struct IwoConfig {
  std::int64_t initial_population = 10;
  std::int64_t max_population = 15;
  std::int64_t min_seeds = 0;
  std::int64_t max_seeds = 5;
  double modulation_index = 3.0;
  double initial_sd = 0.25;
  double final_sd = 1e-4;
  bool operator==(const IwoConfig&) const = default;
};

template <class V>
void visit_fields(V& v, IwoConfig& c) {
  v.integer("initial_population", c.initial_population, {.min = 1, .max = 10000, .doc = "Weeds at the start (Mehrabian and Lucas 2006: 10)"});
  v.integer("max_population", c.max_population, {.min = 1, .max = 10000, .doc = "p_max after competitive exclusion (15)"});
  v.integer("min_seeds", c.min_seeds, {.min = 0, .max = 1000, .doc = "Seeds of the worst weed (0)"});
  v.integer("max_seeds", c.max_seeds, {.min = 1, .max = 1000, .doc = "Seeds of the best weed (5)"});
  v.number("modulation_index", c.modulation_index, {.min = 0, .min_exclusive = true, .max = 10, .doc = "n of the sigma schedule (3)"});
  v.number("initial_sd", c.initial_sd, {.min = 0, .min_exclusive = true, .max = 10, .doc = "sigma_initial as a fraction of the box width (our choice)"});
  v.number("final_sd", c.final_sd, {.min = 0, .min_exclusive = true, .max = 10, .doc = "sigma_final as a fraction of the box width (our choice)"});
}

struct JointLimitsConfig {
  bool enforce = true;
  double lower = 5.0;
  double upper = 115.0;
  double speed = 45.0;
  double penalty = 1000.0;
  bool operator==(const JointLimitsConfig&) const = default;
};

template <class V>
void visit_fields(V& v, JointLimitsConfig& c) {
  v.boolean("enforce", c.enforce,
            {.doc = "Keep every planned segment inside the arm's joint and speed limits, by an exact penalty on eq. (7) (our addition: the "
                    "paper's criterion is unconstrained, and its free optimum swings the arm at several hundred deg/s (about 390 along Fig. 5's path), which the ODE arm's motors "
                    "cannot follow; false = the paper's criterion as printed)"});
  v.number("lower", c.lower,
           {.unit = "deg", .min = -180, .max = 180,
            .doc = "Lowest angle of either joint, planned and commanded (Table 1's set-points stop here): 5 deg inside the hard stop of "
                   "robots/bhattacharyya_2dof.urdf (0), so that a tracking error never runs the ODE arm into it"});
  v.number("upper", c.upper, {.unit = "deg", .min = -180, .max = 360, .doc = "Highest angle of either joint, planned and commanded: 5 deg inside the URDF's hard stop (120)"});
  v.number("speed", c.speed, {.unit = "deg/s", .min = 0, .min_exclusive = true, .max = 3600, .doc = "Highest joint speed (the URDF: 45)"});
  v.number("penalty", c.penalty,
           {.unit = "J*s per rad or rad/s", .min = 0, .min_exclusive = true, .max = 1e9,
            .doc = "Weight of the excess beyond a limit added to F_K (above the constraint's multiplier, a few J s per rad/s here, the "
                   "penalised minimum is the constrained one)"});
}

struct PlannerConfig {
  std::vector<double> via_theta{20, 20, 20, 20, 20, 30, 40, 50, 60, 70, 80, 90};
  std::vector<double> via_phi{25, 35, 45, 55, 60, 60, 60, 60, 60, 60, 60, 60};
  double segment_duration = 0.5;
  std::string energy_model = "derived";
  ArmModelConfig arm;
  double search_half_width_factor = 20.0;
  double quadrature_tolerance = 1e-6;
  JointLimitsConfig limits;
  std::vector<std::string> optimizers{"de", "de_conventional", "pso", "iwo"};
  DeConfig de;
  PsoConfig pso;
  IwoConfig iwo;
  std::int64_t max_iterations = 10000;
  std::int64_t stall_iterations = 20;
  std::int64_t runs = 20;
  bool ode_arm = true;
  bool operator==(const PlannerConfig&) const = default;
};

template <class V>
void visit_fields(V& v, PlannerConfig& c) {
  v.number_list("via_theta", c.via_theta,
                {.unit = "deg", .min = 0, .max = 120, .min_size = 2, .max_size = 1000,
                 .doc = "theta of the via-points, start first (default: Fig. 5's path from (20, 25) to (90, 60) deg in steps of at most 10 deg)"});
  v.number_list("via_phi", c.via_phi,
                {.unit = "deg", .min = 0, .max = 120, .min_size = 2, .max_size = 1000, .doc = "phi of the via-points, as many as via_theta"});
  v.number("segment_duration", c.segment_duration,
           {.unit = "s", .min = 0.01, .max = 60, .doc = "T of eq. (3)-(4), each segment (our choice: 0.5, one command every 500 ms)"});
  v.string("energy_model", c.energy_model,
           {.choices = kEnergyModelChoices,
            .doc = "derived: eq. (5) worked out from eq. (1)'s geometry; printed: eq. (6) as printed (its m2 L2^2 term multiplies "
                   "theta-dot^2, so phi's kinetic energy is missing and F_K can fall without bound)"});
  v.section("arm", c.arm, {.doc = "The arm of eq. (1) and (6)."});
  v.number("search_half_width_factor", c.search_half_width_factor,
           {.min = 0, .min_exclusive = true, .max = 1000,
            .doc = "The box of (a3, b3): +- this x S / T^3, S the larger joint's |delta angle| + |v0| T (our choice: the paper gives none)"});
  v.number("quadrature_tolerance", c.quadrature_tolerance,
           {.unit = "J*s", .min = 1e-15, .max = 1,
            .doc = "Absolute tolerance of the adaptive Simpson quadrature of eq. (7) (default 1e-6, the default of MATLAB's quad, the adaptive Simpson routine of MATLAB 7.9 that the paper ran)"});
  v.section("limits", c.limits, {.doc = "The arm's joint and speed limits every planned segment keeps (not in the paper)."});
  v.string_list("optimizers", c.optimizers,
                {.choices = kOptimizerChoices, .unique = true, .min_size = 1, .max_size = 4,
                 .doc = "Table 4's: de (F as printed), de_conventional (F = de.conventional_scale_factor), pso, iwo"});
  v.section("de", c.de, {.doc = "DE/rand/1/bin of Section 2.2 (eq. 8-12)."});
  v.section("pso", c.pso, {.doc = "Particle swarm optimisation (Table 4)."});
  v.section("iwo", c.iwo, {.doc = "Invasive weed optimisation (Table 4, the paper's ref. [30])."});
  v.integer("max_iterations", c.max_iterations, {.min = 1, .max = 1000000, .doc = "Generations at most (Section 2.2: 10000), for every optimiser"});
  v.integer("stall_iterations", c.stall_iterations,
            {.min = 0, .max = 1000000, .doc = "Stop when the best value stayed exactly the same this many iterations (Section 2.2: 20); 0 = never"});
  v.integer("runs", c.runs, {.min = 1, .max = 10000, .doc = "Independent seeded runs per optimiser (Table 4 reports averages)"});
  v.boolean("ode_arm", c.ode_arm,
            {.doc = "Also drive the ODE arm (robots/bhattacharyya_2dof.urdf, CVODE motors) along the first optimiser's run 0 that keeps "
                    "planner.limits, and along rest-to-rest cubics through the same via-points, and compare eq. (6)'s energy with the "
                    "arm's mechanical and the motors' electrical energy"});
}

// ---- The online experiment (`bhattacharyya/online`, Section 4.2 and Table 3) -------------------

inline constexpr std::array<std::string_view, 2> kJointMappingChoices{"shoulder_moves_phi", "shoulder_moves_theta"};
inline constexpr std::array<std::string_view, 3> kJointOrderChoices{"phi_first", "theta_first", "larger_error_first"};
inline constexpr std::array<std::string_view, 2> kOnlineDecoderChoices{"tree", "oracle"};

struct OnlineConfig {
  std::vector<double> target_theta{30, 30, 60, 60, 90};
  std::vector<double> target_phi{30, 60, 60, 90, 90};
  std::vector<double> start{20, 25};
  std::int64_t runs_per_subject = 20;
  double step = 10.0;
  bool clamp_at_target = true;
  double tolerance = 5.0;
  double max_duration = 120.0;
  double reaction = 0.3;
  double lead_in = 2.0;
  std::string mapping = "shoulder_moves_phi";
  std::string order = "phi_first";
  std::string decoder = "tree";
  double oracle_accuracy = 0.7688;
  std::string optimizer = "de";
  bool ode_arm = false;
  bool operator==(const OnlineConfig&) const = default;
};

template <class V>
void visit_fields(V& v, OnlineConfig& c) {
  v.number_list("target_theta", c.target_theta,
                {.unit = "deg", .min = 0, .max = 120, .min_size = 1, .max_size = 100,
                 .doc = "theta of the targets, one drawn per run (Section 4.2: 30, 30, 60, 60, 90)"});
  v.number_list("target_phi", c.target_phi, {.unit = "deg", .min = 0, .max = 120, .min_size = 1, .max_size = 100, .doc = "phi of the targets (30, 60, 60, 90, 90)"});
  v.number_list("start", c.start,
                {.unit = "deg", .min = 0, .max = 120, .min_size = 2, .max_size = 2, .doc = "(theta, phi) at the start of every run (Fig. 5: 20, 25)"});
  v.integer("runs_per_subject", c.runs_per_subject, {.min = 1, .max = 10000, .doc = "Runs per subject (Section 4.2: 20)"});
  v.number("step", c.step, {.unit = "deg", .min = 0, .min_exclusive = true, .max = 90, .doc = "The set-point's step per command (Table 1: 10)"});
  v.boolean("clamp_at_target", c.clamp_at_target,
            {.doc = "A step that would pass a joint's target stops on it (Fig. 5 (c): \"final phi attained, further motion in phi restricted\")"});
  v.number("tolerance", c.tolerance,
           {.unit = "deg", .min = 0, .max = 45, .doc = "A joint is on target within this (our choice: half a step); both on target = a successful hit"});
  v.number("max_duration", c.max_duration,
           {.unit = "s", .min = 1, .max = 3600,
            .doc = "The stopping criterion (our choice; the paper does not state its own): a run not on target after this long is an "
                   "unsuccessful hit"});
  v.number("reaction", c.reaction,
           {.unit = "s", .min = 0, .max = 5,
            .doc = "From a decision (the arm's new set-point shown) to the person's new imagery (our choice: a visual reaction time)"});
  v.number("lead_in", c.lead_in, {.unit = "s", .min = 0, .max = 60, .doc = "Rest before the first decision (the causal filters settle)"});
  v.string("mapping", c.mapping,
           {.choices = kJointMappingChoices,
            .doc = "Table 1's joints: shoulder_moves_phi reads the printed alpha_sp (alpha is fixed at 90 deg) as phi and keeps theta for "
                   "the elbow; shoulder_moves_theta is the anatomical reading"});
  v.string("order", c.order, {.choices = kJointOrderChoices, .doc = "Which joint the person moves first when both are off target (Fig. 5: phi first)"});
  v.string("decoder", c.decoder,
           {.choices = kOnlineDecoderChoices,
            .doc = "tree: the decoder of `decoder` calibrated on the subject's simulated training sessions (causal filters); oracle: its "
                   "twin, right with probability oracle_accuracy, otherwise one of the six other outputs at random"});
  v.number("oracle_accuracy", c.oracle_accuracy, {.min = 0, .max = 1, .doc = "The oracle twin's accuracy (default: Table 2's NB, 76.88 %)"});
  v.string("optimizer", c.optimizer,
           {.choices = kOptimizerChoices, .doc = "The planner's optimiser for each command's segment (the paper's: de, with planner.de's settings)"});
  v.boolean("ode_arm", c.ode_arm,
            {.doc = "Also drive the ODE arm (robots/bhattacharyya_2dof.urdf, CVODE motors, 1 ms ticks) along every planned segment: "
                    "per run the motors' electrical energy, the largest tracking error, a failed arm ends the run as failed (false: the "
                    "arm is the plan itself, the paper's simulated arm)"});
}

struct Sections {
  ProtocolConfig protocol;
  DecoderConfig decoder;
  OfflineConfig offline;
  PlannerConfig planner;
  OnlineConfig online;
  bool operator==(const Sections&) const = default;
};

template <class V>
void visit_fields(V& v, Sections& c) {
  v.section("protocol", c.protocol, {.doc = "The training sessions of Section 3.2 (the `bhattacharyya/synth` and `bhattacharyya/offline` experiments)."});
  v.section("decoder", c.decoder, {.doc = "The six-class decoder of Section 3.3: CAR, elliptic 8-25 Hz, db4 energies of D3/D4, the classifier tree."});
  v.section("offline", c.offline, {.doc = "The `bhattacharyya/offline` evaluation (Section 4.1: Table 2 and the Friedman test of eq. 14)."});
  v.section("planner", c.planner, {.doc = "The energy-optimal trajectory planner of Section 2 (the `bhattacharyya/planner` experiment: Table 4)."});
  v.section("online", c.online, {.doc = "The online experiment of Section 4.2 (the `bhattacharyya/online` experiment: Table 3)."});
}

}  // namespace bcisim::scenario::bhattacharyya
