#include "engine/run/rakshit2020/calibration_warmup.hpp"

#include <algorithm>
#include <set>

#include "engine/run/decoding/calibration_cache.hpp"
#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/rakshit2020/closed_loop_trial.hpp"

namespace bcisim::run {
namespace {

using Family = scenario::rakshit2020::DecoderFamily;

// The families whose decoders the closed loop calibrates (real or reference; an oracle twin
// needs none), as run_closed_loop chooses them.
std::vector<Family> calibrated_families(const scenario::Scenario& sc) {
  std::vector<Family> out;
  for (const Family f : families_of(sc.rakshit2020.controller.strategy))
    if (scenario::rakshit2020::decoder_source(sc.rakshit2020.online, f) != scenario::rakshit2020::DecoderSource::kOracle) out.push_back(f);
  return out;
}

}  // namespace

bool calibrates_into_cache(const scenario::Scenario& sc) {
  return sc.experiment == scenario::Experiment::kClosedLoop && sc.rakshit2020.online.cache && !calibrated_families(sc).empty();
}

std::vector<SubjectCalibration> calibrations_needed(const std::vector<scenario::Scenario>& scenarios) {
  std::vector<SubjectCalibration> needed;
  std::set<std::string> seen;  // per subject: its key (the family is the entry's, not the key's) and the families
  for (const scenario::Scenario& sc : scenarios) {
    if (!calibrates_into_cache(sc)) continue;
    std::string families;
    for (const Family f : calibrated_families(sc)) {
      families += std::string(scenario::rakshit2020::to_string(f)) + ":" +
                  std::string(scenario::rakshit2020::to_string(scenario::rakshit2020::decoder_source(sc.rakshit2020.online, f))) + ";";
    }
    for (std::int64_t k = 0; k < sc.subjects.count; ++k) {
      const auto subject = static_cast<std::uint64_t>(sc.subjects.first + k);
      if (seen.insert(cache_key(sc, subject, families)).second) needed.push_back(SubjectCalibration{&sc, subject});
    }
  }
  return needed;
}

WarmedCalibration warm_calibration(const SubjectCalibration& calibration, const std::filesystem::path& cache_dir) {
  WarmedCalibration out;
  try {
    const CalibratedDecoders decoders = calibrate_online_decoders(*calibration.scenario, calibration.subject, calibrated_families(*calibration.scenario), cache_dir);
    out.already_cached = std::all_of(decoders.from_cache.begin(), decoders.from_cache.end(), [](const auto& entry) { return entry.second; });
  } catch (const CalibrationFailure& e) {
    out.failure = e.what();
  }
  return out;
}

}  // namespace bcisim::run
