#pragma once
// One subject's online meal session (Ha 2021 Section 3.2) on one kernel::Simulator: the person
// (models/subject/ha2021/meal_person.hpp), his EEG generated in blocks, the three detectors online
// (meal_detectors.hpp: real, or oracle twins), the meal-cycle controller
// (models/control/ha2021/meal_cycle_controller.hpp) and the Caremeal-like robot (CVODE motors and
// ODE arms) stepped in the physics phase. One row per meal.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "eeg_synth/subject_profile.hpp"
#include "engine/kernel/event_log.hpp"
#include "engine/run/ha2021/meal_detectors.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run::ha2021 {

struct MealRow {
  std::uint64_t subject = 0;
  int meal = 0;
  int wanted = 0;           // 0-based container; -1 before he chose
  int served = -1;          // 0-based container; -1 when none was
  bool false_activation = false;   // the triple blink that started it was not his
  bool completed = false;   // back to ready with the spoon home
  std::string failure;      // why not, empty when completed
  double ready_s = 0, eb_s = -1, food_s = -1, feeding_s = -1, at_mouth_s = -1, meal_end_s = -1, done_s = -1;
  double spoon_error_mm = -1;     // spoon bowl vs the mouth point at the end of the move
  double energy_j = 0;            // electrical input to the motors from ready to ready
  int chewing_counted = 0;
  bool wrong_food() const { return served >= 0 && served != wanted; }
};

struct MealSession {
  std::vector<MealRow> rows;
  double listening_s = 0;         // time in the waiting stage (EBs listened to)
  int false_activations = 0;      // accepted triple blinks the person did not make
  int deliberate_blinks = 0;
};

// Faults a test injects into a session (issue 17's numerical faults; no scenario key reaches
// them).
struct MealFaults {
  // Sees every block of recorded EEG (recorded channels x samples, uV) before the detectors do;
  // `first_sample` is the block's first sample in the session (e.g. writes a NaN into it).
  std::function<void(Eigen::MatrixXd& block, std::int64_t first_sample)> eeg;
  // Changes the subject's offline recording before the real detectors are calibrated on it
  // (run_meal; e.g. a dead channel, so that a calibration fails).
  std::function<void(OfflineRecording& recording)> calibration;
};

// real: the subject's calibrated detectors, or nullptr for the oracle twins. trace: trace.csv's
// text to append to, or nullptr. A fault the session cannot go on from (the arm or its motors
// failed, the controller failed, a detector met a non-finite EEG window) fails the open meal
// with its reason and ends the session; it never throws for one.
MealSession run_meal_session(const scenario::Scenario& scenario, std::uint64_t subject, const eeg::SubjectProfile& profile,
                             const CalibratedMealDetectors* real, kernel::EventLog& log, std::string* trace, const MealFaults& faults = {});

}  // namespace bcisim::run::ha2021
