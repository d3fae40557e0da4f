// The plant_step experiment in-process: what it measures, and how a failing solver is reported.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/run/rakshit2020/experiments.hpp"
#include "engine/run/run_scenario.hpp"
#include "engine/scenario/scenario.hpp"

using namespace bcisim;

namespace {
scenario::Scenario shipped(const std::vector<std::string>& sets = {}) {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_plant.yaml", sets);
}
}  // namespace

TEST(PlantStepExperiment, MeasuresTheTableIMotorAndTheSectionIVMargin) {
  const run::ExperimentOutput out = run::execute(run::rakshit2020_experiments(), shipped());
  const auto& m = out.metrics;
  // Steady-state speed per volt, K_T / (K_T K_E + R_a B_m) = 16.13 rad/s/V (REFERENCE.md).
  EXPECT_NEAR(m["motor"]["steady_state_speed_rad_s_per_v"].get<double>(), 16.13, 0.01);
  // Energy books of the run balance (the plant tests check 0.1 %; the run must not lose it).
  EXPECT_LT(m["motor"]["energy"]["balance_relative_error"].get<double>(), 1e-3);
  // The dominant mechanical time constant of Table I: about J R / (K_T K_E + R B) = 0.2 s.
  EXPECT_NEAR(m["motor"]["speed_time_constant_s"].get<double>(), 0.2, 0.01);
  // Section IV: 0 < K < 4.11 with the Table I values (the paper states 4.12).
  EXPECT_NEAR(m["analysis"]["stability_margin_gain"].get<double>(), 4.11, 0.01);
  EXPECT_TRUE(m["analysis"]["routh_stable_below_margin"].get<bool>());
  EXPECT_FALSE(m["analysis"]["routh_stable_above_margin"].get<bool>());
  EXPECT_EQ(m["trials"]["failed"].get<int>(), 0);
  // The step event is in the log at the configured time.
  const auto steps = out.events.select("voltage_step");
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0]->time.ns(), 100'000'000);
}

TEST(PlantStepExperiment, RoundedEq20CoefficientsGiveTheirOwnMargin) {
  const run::ExperimentOutput out = run::execute(run::rakshit2020_experiments(), shipped({"analysis.coefficients=rounded_eq20"}));
  EXPECT_NEAR(out.metrics["analysis"]["stability_margin_gain"].get<double>(), 4.16, 0.01);
}

TEST(PlantStepExperiment, GainAboveTheMarginIsReportedUnstableNotNaN) {
  const run::ExperimentOutput out = run::execute(run::rakshit2020_experiments(), shipped({"analysis.gain=5"}));
  EXPECT_FALSE(out.metrics["analysis"]["linear_step"]["stable"].get<bool>());
  EXPECT_EQ(out.metrics.dump().find("NaN"), std::string::npos);
}

TEST(PlantStepExperiment, SolverFailureIsAFailedTrialWithItsReason) {
  // One internal step per communication step cannot reach the tolerance: CVODE gives up.
  const run::ExperimentOutput out = run::execute(run::rakshit2020_experiments(), shipped({"plant.solver.max_internal_steps=1"}));
  EXPECT_EQ(out.metrics["trials"]["failed"].get<int>(), 1);
  const std::string reason = out.metrics["trials"]["failures"][0]["reason"].get<std::string>();
  EXPECT_NE(reason.find("CV_"), std::string::npos) << reason;
  EXPECT_EQ(out.events.select("solver_failure").size(), 1u);
  EXPECT_NE(out.trials_csv.find("failed"), std::string::npos);
  EXPECT_TRUE(out.metrics["motor"]["steady_state_speed_rad_s_per_v"].is_null());
  EXPECT_EQ(out.metrics.dump().find("NaN"), std::string::npos);
}

TEST(PlantStepExperiment, TraceIsDecimatedFromTheCommunicationSteps) {
  const run::ExperimentOutput out = run::execute(run::rakshit2020_experiments(), shipped({"step_response.trace=true", "step_response.trace_every=0.5"}));
  ASSERT_TRUE(out.trace_csv.has_value());
  // Header + samples at 0, 0.5, ..., 3.0 s.
  EXPECT_EQ(std::count(out.trace_csv->begin(), out.trace_csv->end(), '\n'), 1 + 7);
}
