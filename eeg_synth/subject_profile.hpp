#pragma once
// Subject profiles and the population they are drawn from (DESIGN.md, "EEG model": "Subject
// profiles drawn from a population with its own seed").
//
// Every per-subject parameter of the simulated brain is one row of the table below: name, unit,
// population mean, population SD, and the plausible range [lo, hi] the draw is confined to. One
// table defines the SubjectProfile members (initialised to the population mean), the
// PopulationParams members, the draw and the printed description, so a parameter cannot be
// added to one and forgotten in another.
//
// Sources of the defaults (rough literature figures; the aim is realistic difficulty, not a
// trivially separable signal):
// - 1/f background: exponent 1-2 (Miller et al. 2009; He 2014), resting scalp EEG of some
//   tens of microvolts (Nunez and Srinivasan 2006).
// - Alpha 8.5-12 Hz, individual peak 10 +- 1 Hz (Klimesch 1999). Amplitude: 10-50 uV
//   peak-to-peak (about 10 uV RMS) is the EYES-CLOSED resting alpha ("best seen with eyes closed
//   ... blocked or attenuated by attention, especially visual", IFCN glossary, Noachtar et al. 1999;
//   Kane et al. 2017).
//   Every slide of the calibration and the closed loop is watched with eyes open, so the default
//   is the eyes-open level: the eyes-closed / eyes-open alpha power ratio ("alpha reactivity") of
//   healthy adults is about 2-4 (Barry et al. 2007, Clin Neurophysiol 118:2765, largest drop at
//   posterior sites), i.e. an amplitude factor of 0.5-0.7: 10 uV x 0.6 = 6 uV RMS (was 10 uV, an
//   eyes-closed figure; sd 4 -> 2.5, range [3, 25] -> [1.5, 15] scaled alike).
// - ERD of mu 20-60 % during motor imagery, beta rebound (ERS) after it (Pfurtscheller and Lopes
//   da Silva 1999; Neuper and Pfurtscheller 2001); ERD latency about 400 ms (paper 1, Fig. 9).
// - P300 (P3b) to a task-relevant visual target: parietal maximum, typically about 10-20 uV at Pz
//   in young adults (Polich 2007, Clin Neurophysiol 118:2128), and larger the longer the
//   target-to-target interval (Gonsalvez and Polich 2002, Psychophysiology 39:388); a crossing
//   here comes once per ~35 s repetition. Default 10 uV, the low end, because the calibration
//   pairs each crossing with a non-crossing slide (target probability 0.5 lowers P3b,
//   Duncan-Johnson and Donchin 1977). Was 7 uV ("5-10 uV", the P300-speller range of
//   short-interval flashes, not of an isolated oddball); sd 2 -> 3, range [3, 12] -> [4, 20].
//   The amplitude is the source's, DC-coupled: the amplifier's 0.3 s time constant
//   (GeneratorOptions::amplifier_time_constant_s) lowers the recorded peak by about a quarter,
//   as it does in a real clinical recording. Latency 360 ms, SD about 15 ms (paper 1, Tables VI, XII).
// - Observational ErrP: fronto-central negativity about 250 ms (paper 1 Section I; Chavarriaga,
//   Sobolewski and Millan 2014).
// - SSVEP: a few microvolts at Oz, decreasing with frequency and harmonic number (Herrmann 2001;
//   Regan 1989); onset about 100 ms, build-up over a few hundred ms. Paper 1 Table XIII: peak at
//   7 Hz 7.8-10.9 dB above the neighbouring spectrum.
//   Checked, not changed, against real LED data: on the protocol of paper 2 (Ha et al.
//   2021, Table 1: five LEDs 7.4-13.7 Hz, O1/Oz/O2, training-free EMSI, 3 s 70.7 %, 4 s 83.3 %)
//   the ten default subjects give 80.0 % (3 s) and 87.5 % (4 s) with standard CCA (Lin et al.
//   2006; 5 harmonics), i.e. the simulated SSVEP is, if anything, slightly easier than real LED
//   SSVEP; 1 s windows give 38.5 % there (5 classes).
// - Spontaneous blinks 10-20 per minute at rest, fewer in visual tasks (Bentivoglio et al. 1997),
//   100-200 uV at Fp electrodes.
// - Chewing at 1-2 Hz (Po et al. 2011); temporalis EMG tens of uV at T7/T8 (paper 2, 2.1.4).
// - BCI inefficiency: 15-30 % of users do not reach control with MI (Blankertz et al. 2010;
//   Vidaurre and Blankertz 2010).
#include <cstdint>
#include <string>
#include <vector>

namespace bcisim::eeg {

// X(name, unit, mean, sd, lo, hi, description)
#define BCISIM_EEG_SUBJECT_FIELDS(X)                                                                          \
  X(background_rms_uv, "uV", 12.0, 3.0, 5.0, 25.0, "RMS of the 1/f background over 1-40 Hz, mean over electrodes") \
  X(background_exponent, "1", 1.6, 0.25, 0.8, 2.0, "exponent beta of the 1/f^beta background spectrum")          \
  X(sensor_noise_uv, "uV", 1.5, 0.4, 0.5, 3.0, "white sensor (electrode + amplifier) noise RMS per channel")      \
  X(line_noise_uv, "uV", 3.0, 1.5, 0.5, 10.0, "line interference amplitude at the fundamental (50/60 Hz)")       \
  X(alpha_amplitude_uv, "uV", 6.0, 2.5, 1.5, 15.0, "posterior alpha RMS at its strongest electrode, eyes open (the whole protocol is eyes open)") \
  X(alpha_frequency_hz, "Hz", 10.0, 0.8, 8.5, 12.0, "individual alpha peak frequency")                           \
  X(alpha_bandwidth_hz, "Hz", 1.5, 0.3, 0.8, 2.5, "alpha -3 dB bandwidth")                                      \
  X(alpha_gaze_suppression, "1", 0.3, 0.1, 0.0, 0.6, "fraction of alpha amplitude blocked while gazing at a flicker") \
  X(mu_amplitude_uv, "uV", 8.0, 2.5, 3.0, 15.0, "sensorimotor mu RMS of the hand focus at its strongest electrode") \
  X(mu_frequency_hz, "Hz", 10.5, 0.8, 9.0, 12.5, "mu peak frequency")                                            \
  X(mu_bandwidth_hz, "Hz", 1.5, 0.3, 0.8, 2.5, "mu -3 dB bandwidth")                                            \
  X(beta_amplitude_uv, "uV", 4.0, 1.2, 1.5, 8.0, "sensorimotor beta RMS of the hand focus")                      \
  X(beta_frequency_hz, "Hz", 20.0, 2.5, 15.0, 26.0, "beta peak frequency")                                       \
  X(beta_bandwidth_hz, "Hz", 4.0, 1.0, 2.0, 7.0, "beta -3 dB bandwidth")                                        \
  X(motor_focus_share, "1", 0.5, 0.1, 0.2, 0.8, "mu/beta amplitude of the finger, elbow, shoulder foci relative to the hand focus") \
  X(erd_mu_depth, "1", 0.60, 0.15, 0.20, 0.90, "mu power drop at the imagined part's focus (0.6 = 60 %); the scalp ERD at C3/C4 is diluted by overlapping sources")    \
  X(erd_beta_depth, "1", 0.45, 0.12, 0.10, 0.80, "beta power drop at the imagined part's focus")                 \
  X(erd_latency_s, "s", 0.40, 0.10, 0.20, 0.70, "delay from MI onset to the ERD (paper 1 Fig. 9)")               \
  X(erd_time_constant_s, "s", 0.25, 0.07, 0.10, 0.50, "first-order time constant of ERD onset and recovery")    \
  X(erd_ipsilateral_ratio, "1", 0.25, 0.10, 0.0, 0.5, "ipsilateral ERD depth relative to contralateral")         \
  X(ers_beta_magnitude, "1", 0.60, 0.25, 0.10, 1.50, "post-MI beta rebound, power increase (0.6 = +60 %)")      \
  X(ers_latency_s, "s", 0.50, 0.15, 0.20, 1.00, "delay from MI end to the beta rebound")                         \
  X(ers_duration_s, "s", 1.00, 0.30, 0.40, 2.00, "duration of the beta rebound")                                 \
  X(ssvep_amplitude_uv, "uV", 5.0, 1.6, 1.5, 11.0, "SSVEP fundamental amplitude at 10 Hz at its strongest electrode") \
  X(ssvep_harmonic2_ratio, "1", 0.60, 0.15, 0.20, 1.00, "amplitude of 2f relative to f")                         \
  X(ssvep_harmonic3_ratio, "1", 0.35, 0.10, 0.10, 0.70, "amplitude of 3f relative to f")                         \
  X(ssvep_frequency_exponent, "1", 0.5, 0.2, 0.0, 1.0, "fundamental amplitude scales as (10 Hz / f)^exponent")  \
  X(ssvep_latency_s, "s", 0.12, 0.03, 0.06, 0.20, "onset latency of the SSVEP after gaze onset")                 \
  X(ssvep_rise_time_s, "s", 0.30, 0.10, 0.10, 0.60, "first-order build-up time constant of the SSVEP")           \
  X(ssvep_amplitude_jitter, "1", 0.15, 0.05, 0.0, 0.30, "slow relative fluctuation of the SSVEP amplitude (SD)") \
  X(p300_amplitude_uv, "uV", 10.0, 3.0, 4.0, 20.0, "mean P300 peak amplitude at its strongest electrode (Pz), DC-coupled (before the amplifier's high-pass)") \
  X(p300_amplitude_cv, "1", 0.30, 0.08, 0.10, 0.50, "coefficient of variation of the single-event P300 amplitude") \
  X(p300_latency_s, "s", 0.362, 0.015, 0.320, 0.420, "mean P300 peak latency (paper 1 Table VI: 360-367 ms)")   \
  X(p300_latency_sd_s, "s", 0.015, 0.004, 0.006, 0.030, "SD of single-event P300 latency (Table VI: 14.7 ms)")   \
  X(p300_width_s, "s", 0.07, 0.015, 0.04, 0.11, "Gaussian SD of the P300 wave")                                  \
  X(p300_miss_probability, "1", 0.10, 0.06, 0.0, 0.35, "probability that an oddball elicits no P300")            \
  X(errp_amplitude_uv, "uV", 5.0, 1.5, 1.5, 10.0, "ErrP negativity amplitude at its strongest electrode (FCz)")  \
  X(errp_latency_s, "s", 0.25, 0.02, 0.20, 0.32, "mean latency of the ErrP negativity")                          \
  X(errp_latency_sd_s, "s", 0.02, 0.005, 0.008, 0.04, "SD of single-event ErrP latency")                         \
  X(errp_miss_probability, "1", 0.15, 0.07, 0.0, 0.40, "probability that an observed error elicits no ErrP")     \
  X(blink_rate_per_min, "1/min", 12.0, 5.0, 3.0, 30.0, "spontaneous blink rate (Poisson)")                       \
  X(blink_amplitude_uv, "uV", 120.0, 35.0, 50.0, 250.0, "blink peak amplitude at FPz (linked ears)") \
  X(blink_duration_s, "s", 0.25, 0.05, 0.15, 0.40, "blink duration (rise + fall)")                               \
  X(emg_amplitude_uv, "uV", 40.0, 15.0, 10.0, 100.0, "chewing EMG RMS at T7/T8 inside a burst")                  \
  X(chew_rate_hz, "Hz", 1.5, 0.2, 1.0, 2.0, "chewing rhythm")                                                    \
  X(chew_duty, "1", 0.45, 0.08, 0.30, 0.60, "fraction of a chewing cycle with muscle activity")                  \
  X(bci_inefficiency, "1", 0.20, 0.15, 0.0, 0.85, "latent BCI inefficiency u (already folded into the task parameters)")

struct SubjectProfile {
  std::uint64_t population_seed = 0;
  std::uint64_t subject_index = 0;
#define BCISIM_EEG_PROFILE_MEMBER(name, unit, mean, sd, lo, hi, doc) double name = mean;
  BCISIM_EEG_SUBJECT_FIELDS(BCISIM_EEG_PROFILE_MEMBER)
#undef BCISIM_EEG_PROFILE_MEMBER
};

// A truncated normal: N(mean, sd) confined to [lo, hi].
struct ParamDistribution {
  double mean = 0.0;
  double sd = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};

struct PopulationParams {
#define BCISIM_EEG_POPULATION_MEMBER(name, unit, mean, sd, lo, hi, doc) ParamDistribution name{mean, sd, lo, hi};
  BCISIM_EEG_SUBJECT_FIELDS(BCISIM_EEG_POPULATION_MEMBER)
#undef BCISIM_EEG_POPULATION_MEMBER
};

constexpr std::uint64_t kDefaultPopulationSeed = 20200303;
constexpr std::size_t kDefaultSubjectCount = 10;

// Draws one subject. Each parameter is drawn from its truncated normal (rejection, then a clamp
// after 64 tries) from the stream {population_seed, subject_index, -, "eeg/population"}, in the
// table's order. BCI inefficiency u is a latent: it scales the MI modulation (ERD depths, ERS)
// by (1 - u) and the SSVEP and P300 amplitudes by (1 - u/2) (SSVEP and P300 are less affected
// than MI: Allison et al. 2010); the generator reads only the resulting parameters.
SubjectProfile draw_subject(const PopulationParams& population, std::uint64_t population_seed,
                            std::uint64_t subject_index);
// Subjects 0 .. count-1 of the default population.
std::vector<SubjectProfile> default_subjects(std::size_t count = kDefaultSubjectCount,
                                             std::uint64_t population_seed = kDefaultPopulationSeed);

// One printable row of a profile: name, value, unit, description.
struct ProfileRow {
  std::string name;
  double value = 0.0;
  std::string unit;
  std::string description;
};
// Every parameter in the table's order, preceded by population_seed and subject_index.
std::vector<ProfileRow> describe(const SubjectProfile& profile);
// The population as rows (name, mean, sd, lo, hi, unit).
struct PopulationRow {
  std::string name;
  ParamDistribution distribution;
  std::string unit;
  std::string description;
};
std::vector<PopulationRow> describe(const PopulationParams& population);

}  // namespace bcisim::eeg
