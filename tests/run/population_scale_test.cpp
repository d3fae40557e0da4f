// subjects.population_scale: factors on eeg_synth's population table (run::to_population_params).
#include <gtest/gtest.h>

#include "eeg_synth/subject_profile.hpp"
#include "engine/run/decoding/calibration_session.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/scenario/scenario.hpp"

using namespace bcisim;

namespace {
scenario::Scenario load(std::vector<std::string> sets) {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_decoders.yaml", std::move(sets));
}
}  // namespace

TEST(PopulationScale, FactorOneIsTheDefaultPopulation) {
  const auto sc = load({});
  const eeg::PopulationParams scaled = run::to_population_params(sc.subjects);
  const eeg::PopulationParams plain{};
#define BCISIM_CHECK_ROW(name, unit_, mean_, sd_, lo_, hi_, text_) \
  EXPECT_EQ(scaled.name.mean, plain.name.mean) << #name;           \
  EXPECT_EQ(scaled.name.hi, plain.name.hi) << #name;
  BCISIM_EEG_SUBJECT_FIELDS(BCISIM_CHECK_ROW)
#undef BCISIM_CHECK_ROW
}

TEST(PopulationScale, ScalingOneRowScalesEverySubjectsValueAndNothingElse) {
  // The truncated normal is scale-equivariant: x = mean + sd z lies in [lo, hi] exactly when
  // f x lies in [f lo, f hi], so each subject draws the same z and gets f times the value.
  const auto base = load({});
  const auto strong = load({"subjects.population_scale.ssvep_amplitude_uv=2", "subjects.population_scale.p300_amplitude_uv=0.5"});
  for (std::uint64_t k = 0; k < 10; ++k) {
    const eeg::SubjectProfile a = eeg::draw_subject(run::to_population_params(base.subjects), base.subjects.population_seed, k);
    const eeg::SubjectProfile b = eeg::draw_subject(run::to_population_params(strong.subjects), strong.subjects.population_seed, k);
    EXPECT_DOUBLE_EQ(b.ssvep_amplitude_uv, 2.0 * a.ssvep_amplitude_uv) << "subject " << k;
    EXPECT_DOUBLE_EQ(b.p300_amplitude_uv, 0.5 * a.p300_amplitude_uv) << "subject " << k;
    EXPECT_EQ(b.alpha_amplitude_uv, a.alpha_amplitude_uv) << "subject " << k;
    EXPECT_EQ(b.mu_amplitude_uv, a.mu_amplitude_uv) << "subject " << k;
  }
}

TEST(PopulationScale, TheCalibrationSessionUsesTheScaledPopulation) {
  auto sc = load({"subjects.population_scale.ssvep_amplitude_uv=3", "calibration.repetitions=1"});
  const auto base = load({"calibration.repetitions=1"});
  kernel::EventLog log_a, log_b;
  const auto a = run::simulate_calibration_session(base, 4, log_a, [](const Eigen::Ref<const Eigen::MatrixXd>&) {});
  const auto b = run::simulate_calibration_session(sc, 4, log_b, [](const Eigen::Ref<const Eigen::MatrixXd>&) {});
  EXPECT_DOUBLE_EQ(b.profile.ssvep_amplitude_uv, 3.0 * a.profile.ssvep_amplitude_uv);
}

TEST(PopulationScale, AFactorMustBePositive) {
  try {
    load({"subjects.population_scale.p300_amplitude_uv=0"});
    FAIL() << "a zero factor was accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("subjects.population_scale.p300_amplitude_uv"), std::string::npos) << e.what();
  }
}
