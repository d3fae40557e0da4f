#pragma once
// Which simulated subjects take part: drawn from eeg_synth's population with its own seed, so
// the same people can be reused across scenarios whatever the run's seed.
#include <cstdint>

#include "engine/scenario/schema.hpp"

namespace bcisim::scenario {

struct SubjectsConfig {
  std::int64_t count = 10;            // Rakshit 2020: ten volunteers
  std::int64_t first = 0;             // index of the first subject in the population
  std::uint64_t population_seed = 20200303;  // eeg::kDefaultPopulationSeed
  bool operator==(const SubjectsConfig&) const = default;
};

template <class V>
void visit_fields(V& v, SubjectsConfig& c) {
  v.integer("count", c.count, {.min = 1, .max = 10000, .doc = "Number of subjects"});
  v.integer("first", c.first, {.min = 0, .max = 1'000'000, .doc = "Population index of the first subject (subjects first .. first+count-1)"});
  v.integer("population_seed", c.population_seed,
            {.doc = "Seed of the subject population (separate from the run's seed: subject k is the same person in every scenario)"});
}

}  // namespace bcisim::scenario
