#pragma once
// EegGenerator: the simulated brain's scalp EEG, in microvolts, generated in blocks
// (DESIGN.md, "EEG model").
//
// Every brain and physiological source - 1/f background dipoles, posterior alpha, mu and beta
// at eight motor foci, SSVEP, P300, ErrP, blinks, chewing EMG - is a time course (one row of a
// source block) times a fixed gain column computed once from the spherical head model
// (head_model.hpp) for the montage and reference. A block is then out = G * S^T, one matrix
// product. Sensor noise (independent per channel) and line interference (coupled at the
// electrodes, not volume-conducted) are electrode-level and enter G's last columns directly /
// are added per channel.
//
// The simulated person's state reaches the generator through commands (start_gaze, ...). A
// command takes effect at the first sample whose time is at or after `at`; a command for a time
// before the next sample still to be generated takes effect at that next sample (the generator
// cannot change the past). Commands may be issued for any future time, in any order; they are
// applied in time order (ties in the order issued). Latencies configured in the profile (SSVEP
// onset, ERD latency, ERP latency) are counted from that effective sample.
//
// Random streams (DESIGN.md, "Randomness"): every component has its own stream keyed by
// {seed, subject, trial, "eeg/<component>"} (the subject's anatomy - background dipole layout,
// SSVEP phases - by {population_seed, subject_index, -, "eeg/anatomy"}), and each is consumed in
// sample order, so the output does not depend on how the caller splits generation into blocks:
// generate(1000) equals generate(300) + generate(700), bit for bit.
//
// Hot path: no allocation (buffers sized at construction; event and transient lists reserve
// capacity), no virtual calls; dispatch happens per block.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eeg_synth/biquad.hpp"
#include "eeg_synth/brain_events.hpp"
#include "eeg_synth/head_model.hpp"
#include "eeg_synth/montage.hpp"
#include "eeg_synth/pink_noise_filter.hpp"
#include "eeg_synth/resonator.hpp"
#include "eeg_synth/rotor.hpp"
#include "eeg_synth/subject_profile.hpp"
#include "engine/kernel/random.hpp"
#include "engine/kernel/time.hpp"

namespace bcisim::eeg {

struct GeneratorKey {
  std::uint64_t seed = 0;
  std::uint64_t subject = 0;
  std::uint64_t trial = kernel::StreamKey::kNone;
};

struct GeneratorOptions {
  double line_frequency_hz = 50.0;      // 50 (Europe, Asia: papers 1-3) or 60 (Americas)
  ReferenceSpec reference{};            // linked ears A1/A2 by default (paper 1, Section V.A)
  bool spontaneous_blinks = true;       // initial state; toggle with set_spontaneous_blinks
  int background_dipoles = 12;          // number of 1/f background dipoles
  // Time constant of the amplifier's input coupling (its low-frequency filter), s; 0 = DC-coupled
  // (ideal, the default here so that unit tests see the sources unfiltered). Clinical EEG
  // amplifiers are AC-coupled: a first-order RC high-pass with corner 1 / (2 pi tau). Nihon
  // Kohden's clinical systems (paper 1, Section V.A) default to tau = 0.3 s (0.53 Hz), the usual
  // clinical setting (Japanese EEG practice and JIS T 1203 call for 0.3 s or 0.1 s; clinical
  // amplifiers span 0.1-1.0 s, Gasser, Kneip and Verleger 1982, Psychophysiology 19:237).
  // The scenario key eeg.amplifier_time_constant sets it (engine/scenario/eeg_config.hpp).
  double amplifier_time_constant_s = 0.0;
};

class EegGenerator {
 public:
  static constexpr int kBlockSamples = 256;  // internal block (columns of one matrix product)

  EegGenerator(Montage montage, std::int64_t fs_hz, SubjectProfile profile, GeneratorKey key,
               GeneratorOptions options = {});

  const Montage& montage() const { return montage_; }
  std::int64_t fs_hz() const { return fs_hz_; }
  const SubjectProfile& profile() const { return profile_; }
  int channels() const { return static_cast<int>(montage_.size()); }
  // Index of the next sample to be generated, and its time.
  std::int64_t next_sample() const { return next_sample_; }
  kernel::Time next_sample_time() const { return kernel::sample_time(next_sample_, fs_hz_); }
  // Number of samples to generate so that every sample with time < t exists.
  std::int64_t samples_until(kernel::Time t) const;
  // First sample index whose time is at or after t.
  std::int64_t sample_at_or_after(kernel::Time t) const;

  // Generates the next n_samples into out.leftCols(n_samples): rows = channels (montage order),
  // one column per sample (a sample's channels contiguous), microvolts.
  void generate(std::int64_t n_samples, Eigen::Ref<Eigen::MatrixXd> out);

  // --- The person's state (see the header comment for timing) ---
  // Gaze at a stimulus flickering at f_hz: SSVEP at f, 2f, 3f (those below fs/2) after the
  // subject's latency, first-order build-up; gazing at another stimulus switches frequency.
  void start_gaze(double f_hz, kernel::Time at);
  void stop_gaze(kernel::Time at);
  void start_motor_imagery(MotorImagery kind, kernel::Time at);
  void stop_motor_imagery(kernel::Time at);
  // An event that may elicit an ERP (P300 for a perceived oddball, ErrP for an observed error).
  // Draws whether it is elicited, its latency and amplitude now, and returns the draw for the
  // caller's log.
  ErpDraw emit_erp(ErpKind kind, kernel::Time at);
  // One deliberate blink starting at `at`; amplitude in uV at FPz (the subject's blink amplitude
  // when not given). Returns the amplitude used.
  double blink(kernel::Time at, std::optional<double> amplitude_uv = std::nullopt);
  // Three deliberate blinks spacing_s apart (paper 2: 0.3-0.8 s); returns their onset times.
  std::array<kernel::Time, 3> triple_blink(kernel::Time at, double spacing_s,
                                           std::optional<double> amplitude_uv = std::nullopt);
  // Spontaneous blinks (Poisson at the subject's rate) on or off from `at`.
  void set_spontaneous_blinks(bool enabled, kernel::Time at);
  void start_chewing(kernel::Time at);
  void stop_chewing(kernel::Time at);
  // The spontaneous blinks placed since the last call (for the event log).
  std::vector<BlinkRecord> take_spontaneous_blinks();

 private:
  // The constructor's parts, called in this order (the anatomy stream's draws depend on it).
  void validate_options() const;
  void lay_out_rows();
  Eigen::VectorXd source_column(const SphereHeadModel& head, const std::vector<Dipole>& dipoles, double amplitude_uv) const;
  void build_background(const SphereHeadModel& head, kernel::RandomStream& anatomy);
  void build_rhythms(const SphereHeadModel& head, kernel::RandomStream& anatomy);
  void build_evoked_sources(const SphereHeadModel& head, kernel::RandomStream& anatomy);
  void build_emg(const SphereHeadModel& head);
  void build_electrodes();
  void build_amplifier_highpass();

  enum class EventType : std::uint8_t {
    kGazeStart, kGazeOnset, kGazeStop, kMiStart, kErdOn, kMiStop, kErsOn, kErsOff,
    kChewStart, kChewStop, kBlinksOn, kBlinksOff
  };
  struct PendingEvent {
    std::int64_t sample = 0;
    std::uint64_t seq = 0;
    EventType type = EventType::kGazeStart;
    int arg = 0;
    double value = 0.0;
    std::uint64_t epoch = 0;
  };
  enum class Shape : std::uint8_t { kP300, kErrP, kBlink };
  struct Transient {
    std::int64_t start = 0;   // first sample
    std::int64_t length = 0;  // samples
    int row = 0;
    Shape shape = Shape::kP300;
    double amplitude = 0.0;   // uV (sign included)
    double latency_s = 0.0;   // peak time after start (P300/ErrP), rise time (blink)
    double width_s = 0.0;     // Gaussian SD (P300), fall time (blink)
  };

  void schedule(std::int64_t sample, EventType type, int arg = 0, double value = 0.0, std::uint64_t epoch = 0);
  void apply(const PendingEvent& e);
  void add_blink(std::int64_t start, double amplitude_uv, double duration_s);
  void render(int m, Eigen::Ref<Eigen::MatrixXd> out);
  void render_ssvep(int m);
  void render_transients(int m);
  void render_emg(int m);
  void set_mi_targets(MotorImagery kind, bool erd, double scale_mu, double scale_beta);

  Montage montage_;
  std::int64_t fs_hz_;
  double fs_;
  SubjectProfile profile_;
  GeneratorKey key_;
  GeneratorOptions options_;

  // Mixing: G (channels x rows), source block S (kBlockSamples x rows, one column per source).
  Eigen::MatrixXd gain_;
  Eigen::MatrixXd block_;
  int row_bg_ = 0, n_bg_ = 0, row_alpha_ = 0, row_mu_ = 0, row_beta_ = 0, row_ssvep_ = 0, row_p300_ = 0,
      row_errp_ = 0, row_blink_ = 0, row_emg_ = 0, row_line_ = 0, n_line_harmonics_ = 0, rows_ = 0;

  std::vector<kernel::RandomStream> bg_rng_;
  std::vector<PinkNoiseFilter> bg_filter_;
  std::vector<kernel::RandomStream> alpha_rng_;
  std::array<Resonator, 2> alpha_;
  double alpha_env_ = 1.0, alpha_target_ = 1.0, alpha_k_ = 0.0;
  static constexpr int kFoci = 8;  // 2 hemispheres x 4 foci: index = hemisphere * 4 + focus
  std::vector<kernel::RandomStream> mu_rng_, beta_rng_;
  std::array<Resonator, kFoci> mu_, beta_;
  std::array<double, kFoci> mu_env_{}, mu_target_{}, beta_env_{}, beta_target_{};
  double erd_k_ = 0.0;
  std::optional<MotorImagery> mi_kind_;
  std::uint64_t mi_epoch_ = 0;

  // SSVEP
  kernel::RandomStream ssvep_rng_;
  double ssvep_f_ = 0.0, ssvep_amp_ = 0.0, ssvep_env_ = 0.0, ssvep_target_ = 0.0;
  double ssvep_rise_k_ = 0.0, ssvep_fall_k_ = 0.0, ssvep_jitter_ = 0.0, ssvep_jitter_k_ = 0.0;
  std::array<double, 3> ssvep_phase0_{};  // subject's phase per harmonic, rad
  std::array<Rotor, 3> ssvep_rotor_{};
  std::array<Rotor, 3> line_rotor_{};
  bool gazing_ = false;
  std::uint64_t gaze_epoch_ = 0;

  // ERPs and blinks
  kernel::RandomStream erp_rng_, blink_rng_, spont_rng_;
  std::vector<Transient> transients_;
  bool spont_enabled_ = false;
  std::int64_t next_spont_ = -1;
  std::vector<BlinkRecord> spont_log_;

  // Chewing EMG
  std::vector<kernel::RandomStream> emg_rng_;
  kernel::RandomStream chew_rng_;
  std::array<std::array<Biquad, 4>, 2> emg_filter_;
  double emg_norm_ = 1.0;
  bool chewing_ = false;
  double chew_phase_ = 0.0, chew_dphase_ = 0.0, chew_amp_ = 1.0, chew_balance_ = 0.5;

  // Electrode level
  kernel::RandomStream sensor_rng_;
  Eigen::VectorXd sensor_sd_;
  // Amplifier input coupling: first-order high-pass y[n] = k (x[n] - x[n-1]) + p y[n-1] per
  // channel (bilinear transform of s tau / (1 + s tau)); off when tau = 0.
  bool highpass_ = false;
  double hp_k_ = 1.0, hp_p_ = 0.0;
  Eigen::VectorXd hp_x_, hp_y_;

  std::vector<PendingEvent> events_;
  std::uint64_t seq_ = 0;
  std::int64_t next_sample_ = 0;
};

}  // namespace bcisim::eeg
