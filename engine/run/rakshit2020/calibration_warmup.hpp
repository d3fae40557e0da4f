#pragma once
// `bcisim cache warm` for paper 1's closed loop (issue 18): the calibrations a scenario, or every
// point of a sweep of it, would make, each made once into the calibration cache before the points
// run. An array job of a thousand points over 20 subjects would otherwise calibrate each subject
// in every task that meets it first (and many tasks at once); after warming, every task reads.
//
// Two points share a subject's calibration when their cache keys are equal: cache_key() holds
// only the sections that shape a calibrated model (engine/run/decoding/calibration_cache.hpp), so
// a sweep of controller.lambda or v0 needs each subject once, a sweep of an EEG or decoder key
// once per value.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

struct SubjectCalibration {
  const scenario::Scenario* scenario = nullptr;  // one of the points that need it
  std::uint64_t subject = 0;
};

// Whether the scenario's closed loop calibrates decoders that the cache keeps: a rakshit2020/
// closed_loop run whose strategy uses a family with a real or reference decoder, with online.cache on.
bool calibrates_into_cache(const scenario::Scenario& scenario);

// Every subject's calibration that the scenarios need, each once, in the order first met
// (scenarios in order, subjects ascending). Scenarios that calibrate nothing into the cache add none.
std::vector<SubjectCalibration> calibrations_needed(const std::vector<scenario::Scenario>& scenarios);

struct WarmedCalibration {
  bool already_cached = false;  // every model of the subject was read from the cache
  std::string failure;          // the subject's calibration failed (run::CalibrationFailure): nothing cached
};
// Calibrates the subject into `cache_dir` (or finds it there, checked as any run checks it).
WarmedCalibration warm_calibration(const SubjectCalibration& calibration, const std::filesystem::path& cache_dir);

}  // namespace bcisim::run
